// SPDX-License-Identifier: MIT
#include "bench/AdaptiveTruth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace penumbra {
namespace {

uint64_t mix(uint64_t h, uint64_t v) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    return h ^ (h >> 29);
}

uint64_t batchKey(uint64_t sceneKey, uint64_t seed, uint32_t samples) { return mix(mix(sceneKey, seed), samples); }

} // namespace

AdaptiveTruth::AdaptiveTruth(const PathTracer& tracer, PathTracerOptions options, uint32_t initialSamples,
                             uint32_t maxSamples, TruthCache cache)
    : mTracer(&tracer), mOptions(std::move(options)), mMax(std::max(maxSamples, initialSamples)) {
    if (cache.cache && cache.scene) {
        mCache = cache.cache;
        mSceneKey = ReferenceCache::key(*cache.scene, mOptions, 0);
    }
    const size_t n = size_t(mOptions.width) * mOptions.height * 4;
    mSum.assign(n, 0.0);
    mVar.assign(n, 0.0);
    trace(std::max(initialSamples, 1u));
}

void AdaptiveTruth::trace(uint32_t samples) {
    const auto t0 = std::chrono::steady_clock::now();
    PathTracerOptions options = mOptions;
    options.samplesPerPixel = samples;
    // The first batch is exactly what one render at the options' seed gives.
    options.seed = mOptions.seed + 0x9E3779B97F4A7C15ull * mBatches;
    PathTracedImage part;
    const uint64_t key = mCache ? batchKey(mSceneKey, options.seed, samples) : 0;
    if (std::optional<PathTracedImage> stored = mCache ? mCache->load(key) : std::nullopt) {
        part = std::move(*stored);
        ++mCachedBatches;
    } else {
        part = mTracer->render(options);
        // The cache only saves time: an unwritable folder leaves the batch traced, not lost.
        if (mCache) (void)mCache->store(key, part);
    }
    const size_t n = mSum.size();
    for (size_t i = 0; i < n; ++i) {
        mSum[i] += double(samples) * part.mean.rgba[i];
        const double se = part.standardError.rgba[i];
        mVar[i] += double(samples) * samples * se * se;
    }
    mSamples += samples;
    ++mBatches;
    if (mBatches == 1) {
        mImage = part;
    } else {
        mImage.rays += part.rays;
        mImage.invalidSamples += part.invalidSamples;
        for (size_t i = 0; i < n; ++i) {
            mImage.mean.rgba[i] = float(mSum[i] / mSamples);
            mImage.standardError.rgba[i] = float(std::sqrt(mVar[i]) / mSamples);
        }
    }
    mSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double medianLuminanceNoise(const ImageF& standardError, const metrics::PixelMask& mask) {
    std::vector<float> values;
    for (size_t i = 0; i < mask.size() && i * 4 + 3 < standardError.rgba.size(); ++i)
        if (mask[i]) values.push_back(standardError.rgba[i * 4 + 3]);
    if (values.empty()) return 0.0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

double visibilityNoiseRms(const ImageF& visibility, uint32_t samples, const metrics::PixelMask& mask) {
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < mask.size() && i * 4 < visibility.rgba.size(); ++i) {
        if (!mask[i]) continue;
        const double v = visibility.rgba[i * 4];
        sum += v * (1.0 - v) / double(std::max(samples, 1u));
        ++count;
    }
    return count ? std::sqrt(sum / double(count)) : 0.0;
}

double AdaptiveTruth::noiseRms(const metrics::PixelMask& mask) const {
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < mask.size() && i * 4 + 3 < mImage.standardError.rgba.size(); ++i) {
        if (!mask[i]) continue;
        const double se = mImage.standardError.rgba[i * 4 + 3];
        sum += se * se;
        ++count;
    }
    return count ? std::sqrt(sum / double(count)) : 0.0;
}

AdaptiveTruth::Score AdaptiveTruth::refine(const ErrorOf& error, const metrics::PixelMask& mask) {
    Score s;
    for (;;) {
        s = {.error = error(mImage), .noise = noiseRms(mask), .samples = mSamples};
        s.noiseOk = s.noise < kNoiseRule * s.error;
        if (s.noiseOk || mSamples >= mMax || !(s.error > 0.0)) return s;
        // Noise falls as 1/sqrt(N): N * (ratio / rule)^2 samples would just meet the rule.
        const double ratio = s.noise / (kNoiseRule * s.error);
        const double wanted = 1.2 * double(mSamples) * ratio * ratio;
        const uint32_t total = uint32_t(std::min(std::max(wanted, 2.0 * mSamples), double(mMax)));
        trace(total - mSamples);
    }
}

} // namespace penumbra
