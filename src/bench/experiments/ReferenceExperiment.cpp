// SPDX-License-Identifier: MIT
// reference: one scene (--scene) as the engine draws it and as the path tracer says it should
// look (disc sun of sun.angularDiameter, bounces, and the scene's sky as an importance-sampled
// environment light: SkyEnvironment; with sky.enabled=false the ambient light as a uniform sky)
// -> the error of the engine's HDR image against that ground truth (the sky's pixels included
// when the sky is drawn), the reference's own noise, and PNGs to look at: engine | reference |
// error heat map side by side, plus the reference as EXR with its per-pixel standard error.
// The truth starts at x.spp samples per pixel and is refined up to x.max_spp (default 4 x x.spp,
// x.spp itself with --quick) until it meets the noise rule for the error it measures (noise_ok).
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/BenchScene.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "penumbra/hierarchy/Components.h"
#include "reference/ErrorHeatMap.h"
#include "reference/ExrWriter.h"
#include "reference/ImageMetrics.h"
#include "reference/PathTracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace penumbra {
namespace {

// The engine's default display transform (exposure, Narkowicz's ACES fit, sRGB), for the PNG only.
Image8 display(const ImageF& hdr, float exposureEv) {
    Image8 out{hdr.width, hdr.height, std::vector<uint8_t>(size_t(hdr.width) * hdr.height * 4)};
    const float scale = std::exp2(exposureEv);
    for (size_t i = 0; i < size_t(hdr.width) * hdr.height; ++i) {
        for (int ch = 0; ch < 3; ++ch) {
            const float x = std::max(hdr.rgba[i * 4 + ch], 0.0f) * scale;
            const float t = std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
            const float s = t <= 0.0031308f ? 12.92f * t : 1.055f * std::pow(t, 1.0f / 2.4f) - 0.055f;
            out.rgba[i * 4 + ch] = uint8_t(std::lround(255.0f * s));
        }
        out.rgba[i * 4 + 3] = 255;
    }
    return out;
}

Image8 sideBySide(const std::vector<const Image8*>& images) {
    const uint32_t w = images.front()->width, h = images.front()->height;
    Image8 out{w * uint32_t(images.size()), h, std::vector<uint8_t>(size_t(w) * images.size() * h * 4)};
    for (size_t k = 0; k < images.size(); ++k)
        for (uint32_t y = 0; y < h; ++y)
            std::copy_n(&images[k]->rgba[size_t(y) * w * 4], size_t(w) * 4, &out.rgba[(size_t(y) * out.width + k * w) * 4]);
    return out;
}

class ReferenceExperiment final : public Experiment {
public:
    std::string name() const override { return "reference"; }
    std::string description() const override {
        return "one scene (--scene): the engine's image against its path-traced ground truth, with an error heat map";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        return {{{"x.spp", quick ? "8" : "64"}}};
    }
    Status setUp(BenchContext& c) override {
        auto scene = loadBenchScene(c);
        if (!scene) return scene.error();
        mBench = std::move(*scene);
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        applySceneSettings(c, mBench);
        RenderSettings& settings = c.settings();
        // With the sky drawn, the truth is lit by that sky and the engine runs as configured (by
        // default PBR + physical sky + IBL). Without it, the truth's sky is the constant ambient,
        // which is what the engine lights with only when IBL is off.
        const bool skyLight = settings.sky.enabled;
        if (!skyLight) settings.ibl.enabled = false;
        const SceneView view = c.measure(mBench.loaded.camera, row, {.display = true, .hdr = true});
        const ImageF engine = c.render().capturedHdr();
        auto scene = referenceSceneOf(c.scene(), view, settings);
        if (!scene) return Error{"reference: " + scene.error().message};
        scene->sun.angularDiameterDeg = settings.sun.angularDiameterDeg;
        auto tracer = PathTracer::create(*scene);
        if (!tracer) return tracer.error();
        const uint32_t spp = uint32_t(std::stoul(c.caseValue("x.spp", "64")));
        const uint32_t maxSpp = uint32_t(std::stoul(c.caseValue("x.max_spp", std::to_string(c.options().quick ? spp : 4 * spp))));
        PathTracerOptions options{.width = c.width(), .height = c.height()};
        const auto t0 = std::chrono::steady_clock::now();
        if (skyLight) {
            auto sky = skyEnvironment(view, settings, c.options().quick ? quickSkyEnvironmentOptions() : SkyEnvironmentOptions{});
            if (!sky) return Error{"reference: " + sky.error().message};
            options.environment = *sky;
        }
        const auto t1 = std::chrono::steady_clock::now();
        AdaptiveTruth adaptive(**tracer, options, spp, maxSpp, {&mCache, &*scene});
        const PathTracedImage& first = adaptive.image();

        // Scored: every pixel when the reference draws the sky the engine draws; else the pixels
        // where both show a surface. Surfaces and sky are also scored apart.
        metrics::PixelMask mask(size_t(c.width()) * c.height(), 0), surfaces = mask, skyPixels = mask;
        double noise = 0.0, surfaceNoise = 0.0;
        size_t count = 0, surfaceCount = 0;
        for (size_t i = 0; i < mask.size(); ++i) {
            surfaces[i] = first.mean.rgba[i * 4 + 3] > 0.999f && engine.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
            skyPixels[i] = skyLight && first.mean.rgba[i * 4 + 3] == 0.0f ? 1 : 0;
            mask[i] = skyLight || surfaces[i] ? 1 : 0;
        }
        if (std::count(mask.begin(), mask.end(), uint8_t(1)) == 0) return Error{"reference: no pixel shows a surface"};
        const AdaptiveTruth::Score score = adaptive.refine(
            [&](const PathTracedImage& image) { return metrics::rmse(engine, image.mean, mask); }, mask);
        const PathTracedImage& truth = adaptive.image();
        const double seconds = adaptive.traceSeconds();
        for (size_t i = 0; i < mask.size(); ++i) {
            if (!mask[i]) continue;
            const float se = truth.standardError.rgba[i * 4 + 3];
            if (surfaces[i]) {
                surfaceNoise += double(se) * se;
                ++surfaceCount;
            }
            noise += double(se) * se;
            ++count;
        }
        const double rmsNoise = std::sqrt(noise / double(count));
        const size_t skyCount = size_t(std::count(skyPixels.begin(), skyPixels.end(), uint8_t(1)));
        const double rmse = metrics::rmse(engine, truth.mean, mask);
        const double peak = metrics::brightestChannel(truth.mean, mask);
        row.metrics = {{"rmse_hdr", rmse},
                       {"psnr_hdr", metrics::psnr(engine, truth.mean, peak, mask)},
                       {"ssim", metrics::ssim(engine, truth.mean, peak, mask)},
                       {"reference_noise_rms", rmsNoise},
                       // The rule: a reference scores an image only while its noise is under a
                       // tenth of the error it measures (noise adds in quadrature: < 0.5 %).
                       {"noise_over_error", rmse > 0.0 ? rmsNoise / rmse : 0.0},
                       {"noise_ok", score.noiseOk ? 1.0 : 0.0},
                       {"truth_spp", double(score.samples)},
                       {"rmse_surfaces", metrics::rmse(engine, truth.mean, surfaces)},
                       {"reference_noise_surfaces", surfaceCount ? std::sqrt(surfaceNoise / double(surfaceCount)) : 0.0},
                       // Robust to the few pixels rare high-value paths rule (docs/accuracy.md).
                       {"reference_noise_median", medianLuminanceNoise(truth.standardError, surfaces)},
                       // 0 (and sky_share 0) when no pixel shows the sky, or the sky is not scored.
                       {"rmse_sky", skyCount ? metrics::rmse(engine, truth.mean, skyPixels) : 0.0},
                       {"sky_share", double(skyCount) / double(mask.size())},
                       {"trace_s", seconds},
                       {"sky_table_s", std::chrono::duration<double>(t1 - t0).count()},
                       {"mrays_per_s", double(truth.rays) * 1e-6 / std::max(seconds, 1e-9)}};
        const std::string base = c.options().outDir + "/reference-" + sceneFileName(c.options().scene);
        if (Status s = writeExr(base + ".exr", truth.mean, &truth.standardError); !s) return s;
        const Image8 shown = display(truth.mean, settings.post.exposureEv);
        const Image8 errors = errorHeatMap(engine, truth.mean, mask);
        const Image8& engineShown = c.render().capturedDisplay();
        if (Status s = writePng(base + ".png", shown); !s) return s;
        return writePng(base + "-compare.png", sideBySide({&engineShown, &shown, &errors}));
    }
    void tearDown(BenchContext& c) override {
        releaseScene(mBench.loaded, c.scene(), c.render());
        mBench = BenchScene{};
    }
    ChartSpec chart() const override {
        return {.yMetric = "rmse_hdr", .yLabel = "RMSE against the path-traced reference (HDR)",
                .title = "The engine against its ground truth"};
    }

private:
    static std::string sceneFileName(const std::string& scene) {
        std::string s = scene.substr(scene.find_last_of('/') + 1);
        return s.substr(0, s.find('.'));
    }
    BenchScene mBench;
    ReferenceCache mCache{defaultReferenceCacheFolder()}; // truths traced once, across runs
};

} // namespace

std::unique_ptr<Experiment> makeReferenceExperiment() { return std::make_unique<ReferenceExperiment>(); }

} // namespace penumbra
