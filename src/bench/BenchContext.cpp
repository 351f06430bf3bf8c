// SPDX-License-Identifier: MIT
#include "bench/BenchContext.h"

#include "app/SceneExtraction.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>

namespace penumbra {
namespace {

constexpr double kSlowFrameSeconds = 1.0;
constexpr int kSlowFrames = 5;

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    const size_t i = std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5));
    return v[i];
}

} // namespace

BenchContext::BenchContext(Log& log, RenderContext& render, const BenchOptions& options)
    : mLog(log), mRender(render), mOptions(options) {
    bindSettings(mRegistry, mSettings, mCamera);
}

Status BenchContext::applyCase(const std::vector<std::pair<std::string, std::string>>& settings) {
    mSettings = RenderSettings{};
    mCamera = CameraSettings{};
    mCase = settings;
    for (const auto& [key, value] : settings) {
        if (key.rfind("x.", 0) == 0) continue;
        if (Status s = mRegistry.set(key, value); !s) return s;
    }
    return {};
}

std::string BenchContext::caseValue(const std::string& key, const std::string& fallback) const {
    for (const auto& [k, v] : mCase)
        if (k == key) return v;
    return fallback;
}

float BenchContext::caseFloat(const std::string& key, float fallback) const {
    const std::string v = caseValue(key);
    float out = fallback;
    if (!v.empty()) std::from_chars(v.data(), v.data() + v.size(), out);
    return out;
}

SceneView BenchContext::view(Entity camera, double time) {
    mScene.updateTransforms(time, 1.0 / 60.0);
    return extractSceneView(mScene, camera, float(width()) / float(height()), mRender, time);
}

SceneView BenchContext::measure(Entity camera, BenchRow& row, const CaptureRequest& capture, double time) {
    using Clock = std::chrono::steady_clock;
    const SceneView v = view(camera, time);
    static_assert(kBenchPasses == size_t(PassId::Count));
    std::array<std::vector<double>, kBenchPasses> gpu;
    std::vector<double> total, cpu;
    // Timestamps arrive up to kFramesInFlight frames late: the warm-up absorbs that lag.
    // A setting whose frame takes seconds (brute force on a CPU rasterizer) gets 5 frames.
    // The first frame builds pipelines; the second tells.
    mRender.renderFrame(v, mSettings);
    mRender.waitIdle();
    const auto w0 = Clock::now();
    mRender.renderFrame(v, mSettings);
    mRender.waitIdle();
    const bool slow = std::chrono::duration<double>(Clock::now() - w0).count() > kSlowFrameSeconds;
    const int warmup = slow ? 2 : mOptions.warmupFrames, measured = slow ? kSlowFrames : mOptions.measuredFrames;
    for (int i = 2; i < warmup; ++i) mRender.renderFrame(v, mSettings);
    row.frames = measured;
    for (int i = 0; i < measured; ++i) {
        const auto t0 = Clock::now();
        mRender.renderFrame(v, mSettings);
        cpu.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        const RenderStats s = mRender.stats();
        double sum = 0.0;
        for (size_t p = 0; p < kBenchPasses; ++p) {
            if (s.gpuMs[p] >= 0.0) {
                gpu[p].push_back(s.gpuMs[p]);
                sum += s.gpuMs[p];
            }
        }
        total.push_back(sum);
    }
    mRender.waitIdle();
    for (size_t p = 0; p < kBenchPasses; ++p) {
        row.gpuMedianMs[p] = percentile(gpu[p], 0.5);
        row.gpuP95Ms[p] = percentile(gpu[p], 0.95);
    }
    row.gpuTotalMedianMs = percentile(total, 0.5);
    row.gpuTotalP95Ms = percentile(total, 0.95);
    row.cpuMedianMs = percentile(cpu, 0.5);
    row.cpuP95Ms = percentile(cpu, 0.95);
    if (capture.display || capture.hdr || capture.vertexPositions || capture.countLights)
        mRender.renderFrame(v, mSettings, capture);
    return v;
}

} // namespace penumbra
