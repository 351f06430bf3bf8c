// SPDX-License-Identifier: MIT
// ambient: the engine's light from the sky, scored against the path tracer lit by the same sky
// (SkyEnvironment: the CPU atmosphere reference or the painted gradient, importance sampled, with
// every bounce). Techniques: "none" (no ambient light: the floor), "constant" (the seed's uniform
// ambient colour, ibl.enabled=false) and "ibl" (SH9 irradiance + the prefiltered GGX mip chain).
// Ambient occlusion (the post-stack issue) will be a fourth: a case value of x.ambient that sets
// its keys in applyTechnique().
//
// What is scored: the pixels the sun does not reach (the path tracer's share of the disc is 0 on
// the pixel and its neighbours), with the sun at the scene's own intensity. There the engine's
// image is its ambient term alone and the truth is all the indirect light (sky light, its
// bounces and the sun's bounces). Turning the sun off instead would darken the physical sky too
// (the sky is the sun's light scattered), so the sky that lights the scene would not be the one
// the scene has. Aerial perspective is off in the engine (the path tracer has no air between
// surfaces), so the comparison is of surface light only.
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/BenchScene.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "penumbra/hierarchy/Components.h"
#include "reference/ImageMetrics.h"
#include "reference/PathTracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace penumbra {
namespace {

using Case = std::vector<std::pair<std::string, std::string>>;

constexpr uint32_t kDiscSamples = 16;  // sun-visibility rays per pixel for the shadow mask
constexpr int kMaskMargin = 2;          // pixels of margin around anything the sun reaches
// The truth's samples per pixel: first traced, and the most the noise rule may ask for.
constexpr uint32_t kTruthSpp = 128, kTruthSppMax = 2048, kTruthSppQuick = 16, kTruthSppQuickMax = 64;

double luminance(const glm::vec4& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

struct Truth {
    std::unique_ptr<PathTracer> tracer;
    AdaptiveTruth truth; // refined per row until it meets the noise rule for that row's error
    metrics::PixelMask shadowed; // surface pixels the sun does not reach, with a margin
    metrics::PixelMask surfaces;
    double skySeconds = 0.0;
    bool skyFromCache = false;
};

class AmbientExperiment final : public Experiment {
public:
    std::string name() const override { return "ambient"; }
    std::string description() const override {
        return "the engine's sky light (none, constant ambient, IBL) against the path tracer lit by the same sky, "
               "in the pixels the sun does not reach (default and terrain scenes)";
    }
    std::vector<Case> cases(bool) const override {
        std::vector<Case> out;
        for (const char* scene : {"default", "terrain"})
            for (const char* technique : {"none", "constant", "ibl"}) out.push_back({{"x.scene", scene}, {"x.ambient", technique}});
        return out;
    }
    Status setUp(BenchContext&) override { return {}; }
    Status run(BenchContext& c, BenchRow& row) override {
        const std::string sceneName = c.caseValue("x.scene", "default");
        if (mLoaded != sceneName) {
            if (!mLoaded.empty()) releaseScene(mBench.loaded, c.scene(), c.render());
            mLoaded.clear();
            auto scene = loadBenchScene(c, sceneName);
            if (!scene) return scene.error();
            mBench = std::move(*scene);
            mLoaded = sceneName;
        }
        applySceneSettings(c, mBench);
        RenderSettings& settings = c.settings();
        settings.sky.enabled = true;
        settings.atmosphere.aerialPerspective = 2;
        if (Status s = applyTechnique(c.caseValue("x.ambient", "ibl"), settings); !s) return s;
        const SceneView view = c.measure(mBench.loaded.camera, row, {.hdr = true});
        const ImageF engine = c.render().capturedHdr();
        auto truth = reference(c, view, sceneName);
        if (!truth) return truth.error();
        Truth& t = **truth;
        const AdaptiveTruth::Score score = t.truth.refine(
            [&](const PathTracedImage& image) { return metrics::rmse(engine, image.mean, t.shadowed); }, t.shadowed);
        const PathTracedImage& image = t.truth.image();

        double relative = 0.0;
        size_t count = 0;
        for (size_t i = 0; i < t.shadowed.size(); ++i) {
            if (!t.shadowed[i]) continue;
            const uint32_t x = uint32_t(i % engine.width), y = uint32_t(i / engine.width);
            const double want = luminance(image.mean.at(x, y));
            relative += std::abs(luminance(engine.at(x, y)) - want) / std::max(want, 1e-6);
            ++count;
        }
        if (count == 0) return Error{"ambient: scene '" + sceneName + "' has no pixel the sun does not reach"};
        const double peak = metrics::brightestChannel(image.mean, t.shadowed);
        row.metrics = {{"rmse_shadowed", score.error},
                       {"psnr_shadowed", metrics::psnr(engine, image.mean, peak, t.shadowed)},
                       {"mean_rel_shadowed", relative / double(count)},
                       {"rmse_surfaces", metrics::rmse(engine, image.mean, t.surfaces)},
                       {"shadowed_share", double(count) / double(t.shadowed.size())},
                       {"reference_noise_rms", score.noise},
                       {"noise_over_error", score.ratio()},
                       // 1: the truth met the noise rule for this row; 0: the cap was hit first,
                       // and the row's error is an upper bound.
                       {"noise_ok", score.noiseOk ? 1.0 : 0.0},
                       {"truth_spp", double(score.samples)},
                       {"trace_s", t.truth.traceSeconds()},
                       {"sky_table_s", t.skySeconds},
                       {"sky_from_cache", t.skyFromCache ? 1.0 : 0.0}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        if (!mLoaded.empty()) releaseScene(mBench.loaded, c.scene(), c.render());
        mLoaded.clear();
        mBench = BenchScene{};
        mTruths.clear();
    }
    ChartSpec chart() const override {
        return {.yMetric = "mean_rel_shadowed",
                .yLabel = "mean relative luminance error where the sun does not reach",
                .title = "Ambient light against the path-traced sky light (one point per scene)",
                .logY = true,
                .seriesKey = "x.ambient"};
    }

private:
    static Status applyTechnique(const std::string& technique, RenderSettings& s) {
        if (technique == "none") {
            s.ibl.enabled = false;
            s.sun.ambientIntensity = 0.0f;
        } else if (technique == "constant") {
            s.ibl.enabled = false;
        } else if (technique == "ibl") {
            s.ibl.enabled = true;
            s.ibl.rebuildAtOnce = true; // the maps complete before the first measured frame
        } else {
            return Error{"ambient: x.ambient must be none, constant or ibl, not '" + technique + "'"};
        }
        return {};
    }

    // The path tracer's image of the scene under its sky and the mask of pixels the sun does not
    // reach; once per scene (it does not depend on the technique).
    Result<Truth*> reference(BenchContext& c, const SceneView& view, const std::string& sceneName) {
        if (auto it = mTruths.find(sceneName); it != mTruths.end()) return &it->second;
        auto scene = referenceSceneOf(c.scene(), view, c.settings());
        if (!scene) return Error{"ambient: scene '" + sceneName + "': " + scene.error().message};
        scene->sun.angularDiameterDeg = c.settings().sun.angularDiameterDeg;
        auto tracer = PathTracer::create(*scene);
        if (!tracer) return tracer.error();
        Truth t;
        t.tracer = std::move(*tracer);
        const auto t0 = std::chrono::steady_clock::now();
        auto sky = skyEnvironment(view, c.settings(),
                                  c.options().quick ? quickSkyEnvironmentOptions() : SkyEnvironmentOptions{}, &t.skyFromCache);
        if (!sky) return Error{"ambient: " + sky.error().message};
        const auto t1 = std::chrono::steady_clock::now();
        const bool quick = c.options().quick;
        PathTracerOptions options{.width = c.width(), .height = c.height()};
        options.environment = *sky;
        t.truth = AdaptiveTruth(*t.tracer, options, quick ? kTruthSppQuick : kTruthSpp, quick ? kTruthSppQuickMax : kTruthSppMax,
                                {&mCache, &*scene});
        t.skySeconds = std::chrono::duration<double>(t1 - t0).count();
        const PathTracedImage& image = t.truth.image();
        const ImageF visibility = t.tracer->sunVisibility(options, kDiscSamples);
        const int w = int(c.width()), h = int(c.height());
        t.shadowed.assign(size_t(w) * h, 0);
        t.surfaces.assign(size_t(w) * h, 0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                t.surfaces[i] = image.mean.rgba[i * 4 + 3] > 0.999f ? 1 : 0;
                bool dark = t.surfaces[i] != 0;
                for (int dy = -kMaskMargin; dark && dy <= kMaskMargin; ++dy)
                    for (int dx = -kMaskMargin; dark && dx <= kMaskMargin; ++dx) {
                        const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                        const glm::vec4 v = visibility.at(uint32_t(xx), uint32_t(yy));
                        dark = v.a > 0.0f && v.r == 0.0f; // a surface that sees none of the disc
                    }
                t.shadowed[i] = dark ? 1 : 0;
            }
        std::printf("ambient: %s traced in %.1f s (sky table %.1f s%s)\n", sceneName.c_str(), t.truth.traceSeconds(),
                    t.skySeconds, t.skyFromCache ? ", from the cache" : "");
        return &mTruths.emplace(sceneName, std::move(t)).first->second;
    }

    BenchScene mBench;
    std::string mLoaded;
    ReferenceCache mCache{defaultReferenceCacheFolder()}; // truths traced once, across runs
    std::map<std::string, Truth> mTruths;
};

} // namespace

std::unique_ptr<Experiment> makeAmbientExperiment() { return std::make_unique<AmbientExperiment>(); }

} // namespace penumbra
