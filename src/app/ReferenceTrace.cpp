// SPDX-License-Identifier: MIT
#include "app/ReferenceTrace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace penumbra {

ReferenceTrace::~ReferenceTrace() { cancel(); }

uint32_t ReferenceTrace::batchSamples(uint32_t index, uint32_t done, uint32_t target) {
    if (done >= target) return 0;
    return std::min(index == 0 ? 2u : 4u, target - done);
}

void ReferenceTrace::start(ReferenceScene scene, PathTracerOptions options, uint32_t targetSamples, Prepare prepare) {
    cancel();
    {
        std::lock_guard lock(mMutex);
        mProgress = ReferenceProgress{.target = targetSamples, .running = true};
        mImage = PathTracedImage{};
        mVersion++;
    }
    mCancel = false;
    mThread = std::thread(&ReferenceTrace::run, this, std::move(scene), options, targetSamples, std::move(prepare));
}

void ReferenceTrace::cancel() {
    mCancel = true;
    if (mThread.joinable()) mThread.join();
    std::lock_guard lock(mMutex);
    mProgress.running = false;
}

void ReferenceTrace::clear() {
    cancel();
    std::lock_guard lock(mMutex);
    mProgress = ReferenceProgress{};
    mImage = PathTracedImage{};
    mVersion++;
}

ReferenceProgress ReferenceTrace::progress() const {
    std::lock_guard lock(mMutex);
    return mProgress;
}

uint64_t ReferenceTrace::version() const {
    std::lock_guard lock(mMutex);
    return mVersion;
}

PathTracedImage ReferenceTrace::image() const {
    std::lock_guard lock(mMutex);
    return mImage;
}

void ReferenceTrace::run(ReferenceScene scene, PathTracerOptions options, uint32_t target, Prepare prepare) {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    auto fail = [&](const std::string& message) {
        std::lock_guard lock(mMutex);
        mProgress.error = message;
        mProgress.running = false;
    };
    if (prepare)
        if (Status s = prepare(options); !s) return fail(s.error().message);
    auto tracer = PathTracer::create(scene, options.threads);
    if (!tracer) return fail(tracer.error().message);
    const size_t pixels = size_t(options.width) * options.height;
    // Running sums: samples x mean, and samples^2 x variance of the batch mean, per channel.
    std::vector<double> sum(pixels * 4, 0.0), var(pixels * 4, 0.0);
    uint64_t rays = 0, invalid = 0;
    uint32_t done = 0;
    const uint64_t seed = options.seed;
    for (uint32_t batch = 0; !mCancel; ++batch) {
        const uint32_t n = batchSamples(batch, done, target);
        if (n == 0) break;
        options.samplesPerPixel = n;
        options.seed = seed + 0x9E3779B97F4A7C15ull * batch;
        const PathTracedImage part = (*tracer)->render(options);
        for (size_t i = 0; i < pixels * 4; ++i) {
            sum[i] += double(n) * part.mean.rgba[i];
            const double se = part.standardError.rgba[i];
            var[i] += double(n) * n * se * se;
        }
        rays += part.rays;
        invalid += part.invalidSamples;
        done += n;

        PathTracedImage image{.mean = {options.width, options.height, std::vector<float>(pixels * 4)},
                              .standardError = {options.width, options.height, std::vector<float>(pixels * 4)},
                              .rays = rays,
                              .invalidSamples = invalid};
        double noise = 0.0;
        size_t surface = 0;
        for (size_t i = 0; i < pixels * 4; ++i) {
            image.mean.rgba[i] = float(sum[i] / done);
            image.standardError.rgba[i] = float(std::sqrt(var[i]) / done);
        }
        for (size_t p = 0; p < pixels; ++p) {
            if (image.mean.rgba[p * 4 + 3] <= 0.0f) continue;
            const double se = image.standardError.rgba[p * 4 + 3];
            noise += se * se;
            ++surface;
        }
        std::lock_guard lock(mMutex);
        mImage = std::move(image);
        mVersion++;
        mProgress.samples = done;
        mProgress.noiseRms = surface ? std::sqrt(noise / double(surface)) : 0.0;
        mProgress.seconds = elapsed();
    }
    std::lock_guard lock(mMutex);
    mProgress.running = false;
    mProgress.seconds = elapsed();
}

} // namespace penumbra
