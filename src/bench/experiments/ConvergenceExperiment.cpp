// SPDX-License-Identifier: MIT
// convergence: does the path tracer's error fall as 1/sqrt(N), and does its own noise estimate
// say how large that error is? One scene (--scene, default `default`) traced under the uniform
// ambient sky and under its physical sky (SkyEnvironment, importance sampled), at 4..64 samples
// per pixel, each image from a seed of its own, against an independent high-sample image of the
// same sky. Per row: the RMS error against that image with the image's own noise taken out in
// quadrature, the RMS of the per-pixel standard error the tracer estimated, and their ratio (1
// when the estimator is right). No GPU image is scored.
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/BenchScene.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "reference/PathTracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>

namespace penumbra {
namespace {

constexpr uint32_t kReferenceSpp = 1024, kReferenceSppQuick = 128;
constexpr uint64_t kReferenceSeed = 0xC0FFEEull;

struct SkyTruth {
    std::unique_ptr<PathTracer> tracer;
    PathTracerOptions options;
    PathTracedImage reference;
    double referenceNoiseSquared = 0.0; // mean over surface pixels and channels of its SE^2
};

class ConvergenceExperiment final : public Experiment {
public:
    std::string name() const override { return "convergence"; }
    std::string description() const override {
        return "one scene (--scene): path-traced error and estimated noise against samples per pixel, uniform and physical sky";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const std::vector<const char*> spp = quick ? std::vector<const char*>{"4", "16"}
                                                   : std::vector<const char*>{"4", "8", "16", "32", "64"};
        for (const char* sky : {"uniform", "physical"})
            for (const char* n : spp) out.push_back({{"x.sky", sky}, {"x.spp", n}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto scene = loadBenchScene(c);
        if (!scene) return scene.error();
        mBench = std::move(*scene);
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const std::string sky = c.caseValue("x.sky", "physical");
        auto truth = skyTruth(c, sky);
        if (!truth) return truth.error();
        const SkyTruth& t = **truth;
        const uint32_t spp = uint32_t(std::stoul(c.caseValue("x.spp", "16")));
        PathTracerOptions options = t.options;
        options.samplesPerPixel = spp;
        options.seed = t.options.seed + 0x9E3779B97F4A7C15ull * spp;
        const PathTracedImage image = t.tracer->render(options);
        double squared = 0.0, estimated = 0.0, luminance = 0.0;
        size_t count = 0;
        metrics::PixelMask surfaces(size_t(options.width) * options.height, 0);
        std::vector<double> perPixel; // luminance variance of the mean per surface pixel
        for (size_t p = 0; p < size_t(options.width) * options.height; ++p) {
            if (!(t.reference.mean.rgba[p * 4 + 3] > 0.999f)) continue; // surfaces only: the sky seen directly has no noise
            for (size_t ch = 0; ch < 3; ++ch) {
                const double d = double(image.mean.rgba[p * 4 + ch]) - t.reference.mean.rgba[p * 4 + ch];
                squared += d * d;
                estimated += double(image.standardError.rgba[p * 4 + ch]) * image.standardError.rgba[p * 4 + ch];
            }
            luminance += double(image.standardError.rgba[p * 4 + 3]) * image.standardError.rgba[p * 4 + 3];
            perPixel.push_back(double(image.standardError.rgba[p * 4 + 3]) * image.standardError.rgba[p * 4 + 3]);
            surfaces[p] = 1;
            ++count;
        }
        if (count == 0) return Error{"convergence: no pixel shows a surface"};
        const double error = std::sqrt(std::max(squared / double(3 * count) - t.referenceNoiseSquared, 0.0));
        const double noise = std::sqrt(estimated / double(3 * count));
        // How much of the estimated variance the noisiest 1 % of pixels hold.
        std::sort(perPixel.begin(), perPixel.end(), std::greater<>());
        double top = 0.0;
        for (size_t i = 0; i < std::max<size_t>(perPixel.size() / 100, 1); ++i) top += perPixel[i];
        row.metrics = {{"spp", double(spp)},
                       {"rmse_vs_reference", error},
                       {"estimated_noise_rms", noise},
                       {"error_over_estimate", noise > 0.0 ? error / noise : 0.0},
                       {"estimated_noise_luminance", std::sqrt(luminance / double(count))},
                       {"median_noise_luminance", medianLuminanceNoise(image.standardError, surfaces)},
                       {"top1pct_variance_share", luminance > 0.0 ? top / luminance : 0.0},
                       {"reference_noise_rms", std::sqrt(t.referenceNoiseSquared)},
                       {"reference_spp", double(t.options.samplesPerPixel)}};
        return {};
    }
    Status finish(BenchContext&, const std::vector<BenchRow>& rows) override {
        // Least-squares slope of log error over log spp per sky: -0.5 is 1/sqrt(N).
        std::map<std::string, std::array<double, 5>> fit; // n, sx, sy, sxx, sxy
        for (const BenchRow& r : rows) {
            const double e = r.metric("rmse_vs_reference");
            if (!(e > 0.0)) continue;
            std::string sky;
            for (const auto& [k, v] : r.settings)
                if (k == "x.sky") sky = v;
            const double x = std::log(r.metric("spp")), y = std::log(e);
            auto& f = fit[sky];
            f[0] += 1; f[1] += x; f[2] += y; f[3] += x * x; f[4] += x * y;
        }
        for (const auto& [sky, f] : fit) {
            const double d = f[0] * f[3] - f[1] * f[1];
            if (f[0] >= 2 && d > 0.0)
                std::printf("convergence: %s sky: slope of log RMS error over log spp %.3f (1/sqrt(N): -0.5)\n", sky.c_str(),
                            (f[0] * f[4] - f[1] * f[2]) / d);
        }
        return {};
    }
    void tearDown(BenchContext& c) override {
        releaseScene(mBench.loaded, c.scene(), c.render());
        mBench = BenchScene{};
        mTruths.clear();
    }
    ChartSpec chart() const override {
        return {.xLabel = "samples per pixel", .xMetric = "spp", .yMetric = "rmse_vs_reference",
                .yLabel = "RMS error against a 1024-spp image (its noise removed)",
                .title = "Path tracer convergence", .logY = true, .logX = true, .seriesKey = "x.sky"};
    }

private:
    Result<const SkyTruth*> skyTruth(BenchContext& c, const std::string& sky) {
        if (auto it = mTruths.find(sky); it != mTruths.end()) return &it->second;
        if (sky != "uniform" && sky != "physical")
            return Error{"convergence: x.sky must be uniform or physical, not '" + sky + "'"};
        applySceneSettings(c, mBench);
        RenderSettings& settings = c.settings();
        settings.sky.model = int(SkyModel::Physical);
        const SceneView view = c.view(mBench.loaded.camera, 0.0);
        auto scene = referenceSceneOf(c.scene(), view, settings);
        if (!scene) return Error{"convergence: " + scene.error().message};
        scene->sun.angularDiameterDeg = settings.sun.angularDiameterDeg;
        auto tracer = PathTracer::create(*scene);
        if (!tracer) return tracer.error();
        SkyTruth t{.tracer = std::move(*tracer)};
        t.options = {.width = c.width(), .height = c.height(),
                     .samplesPerPixel = c.options().quick ? kReferenceSppQuick : kReferenceSpp, .seed = kReferenceSeed};
        if (sky == "physical") {
            auto environment = skyEnvironment(view, settings, c.options().quick ? quickSkyEnvironmentOptions() : SkyEnvironmentOptions{});
            if (!environment) return Error{"convergence: " + environment.error().message};
            t.options.environment = *environment;
        }
        t.reference = t.tracer->render(t.options);
        double noise = 0.0;
        size_t count = 0;
        for (size_t p = 0; p < size_t(c.width()) * c.height(); ++p) {
            if (!(t.reference.mean.rgba[p * 4 + 3] > 0.999f)) continue;
            for (size_t ch = 0; ch < 3; ++ch)
                noise += double(t.reference.standardError.rgba[p * 4 + ch]) * t.reference.standardError.rgba[p * 4 + ch];
            ++count;
        }
        t.referenceNoiseSquared = count ? noise / double(3 * count) : 0.0;
        return &mTruths.emplace(sky, std::move(t)).first->second;
    }

    BenchScene mBench;
    std::map<std::string, SkyTruth> mTruths;
};

} // namespace

std::unique_ptr<Experiment> makeConvergenceExperiment() { return std::make_unique<ConvergenceExperiment>(); }

} // namespace penumbra
