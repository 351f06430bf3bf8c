// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// Timed passes, in PassId order (shadow, scene, post, overlay, prepass, lightcull, lighting).
inline constexpr size_t kBenchPasses = 8;

// One point of a sweep: the settings it ran with, its timings and its error metrics.
struct BenchRow {
    std::vector<std::pair<std::string, std::string>> settings; // parameter key -> value
    std::array<double, kBenchPasses> gpuMedianMs{}; // per pass; <0 = not run
    std::array<double, kBenchPasses> gpuP95Ms{};
    double gpuTotalMedianMs = 0.0;
    double gpuTotalP95Ms = 0.0;
    double cpuMedianMs = 0.0;
    double cpuP95Ms = 0.0;
    int frames = 0; // measured frames (fewer than BenchOptions::measuredFrames when a frame takes seconds)
    std::vector<std::pair<std::string, double>> metrics; // name -> value (lower is better unless noted)
    double metric(const std::string& name) const {
        for (const auto& [n, v] : metrics)
            if (n == name) return v;
        return 0.0;
    }
};

struct BenchOptions {
    std::string experiment;
    std::string outDir = "out/bench";
    uint32_t width = 1280;
    uint32_t height = 720;
    std::string device;
    bool quick = false;
    bool validation = false;
    int warmupFrames = 5;
    int measuredFrames = 30;
    std::string scene = "default"; // the scene of scene-level experiments (quality)
    bool saveProfile = false;      // quality: write the rows into the quality profile
    std::string profilePath;       // empty: installedQualityProfilePath()
};

// What a chart plots: x = a timing column, y = a metric.
struct ChartSpec {
    std::string xLabel = "GPU ms per frame (median)";
    std::string xMetric; // empty: x is the GPU frame time; else a metric

    std::string yMetric;
    std::string yLabel;
    std::string title;
    bool logY = false;
    bool logX = false;
    // Set: one line per value of this setting (x ascending), instead of points and a Pareto front.
    std::string seriesKey;
};

} // namespace penumbra
