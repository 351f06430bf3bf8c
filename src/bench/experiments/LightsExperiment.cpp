// SPDX-License-Identifier: MIT
// lights: the `lights` demo scene with 16..65536 point and spot lights x the four light pipelines
// -> GPU ms per pass, lights evaluated per pixel, and the image difference from brute-force
// forward at the same count, and (up to kTruthLimit lights) the error of the engine's HDR image
// against the path-traced ground truth of the same frame: the point and spot lights as the path
// tracer has them (shadowed, bounced), the disc sun (below the horizon here: off), the scene's
// sky as an environment light; the truth is refined until it meets the noise rule or its cap
// (noise_ok). Writes DIR/lights-profile.json: the fastest pipeline per light
// count on this device, the rules `render.pipeline=auto` follows (resources/profiles/).
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "bench/experiments/LightsSceneRig.h"
#include "penumbra/render/LightingProfile.h"
#include "penumbra/render/RenderContext.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

namespace penumbra {
namespace {

// Brute-force forward on a CPU rasterizer beyond this many lights takes most of a minute a
// frame at 1280x720.
constexpr uint32_t kForwardLimitOnCpu = 1024;
const char* const kPipelines[] = {"forward", "forwardplus", "deferred", "clustered"};
// The path tracer evaluates every light at every bounce: scored against the truth up to this count.
constexpr uint32_t kTruthLimit = 1024;
// The truth's samples per pixel: first traced, and the most the noise rule may ask for.
constexpr uint32_t kTruthSpp = 16, kTruthSppMax = 64, kTruthSppQuick = 4, kTruthSppQuickMax = 16;

struct LightsTruth {
    std::unique_ptr<PathTracer> tracer;
    AdaptiveTruth truth;
    metrics::PixelMask surfaces; // pixels where both images show a surface
};

class LightsExperiment final : public Experiment {
public:
    std::string name() const override { return "lights"; }
    std::string description() const override {
        return "point/spot light count 16..65536 x forward, Forward+, deferred, clustered: ms and lights per pixel";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const std::vector<int> counts =
            quick ? std::vector<int>{16, 256} : std::vector<int>{16, 64, 256, 1024, 4096, 16384, 65536};
        for (int n : counts)
            for (const char* p : kPipelines) out.push_back({{"lights.count", std::to_string(n)}, {"render.pipeline", p}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        mSkipForward = c.render().deviceName().find("llvmpipe") != std::string::npos;
        return mRig.setUp(c);
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const auto count = uint32_t(c.settings().lights.count);
        SceneView view;
        if (Status s = mRig.measure(c, row, count <= kTruthLimit, &view); !s) return s;
        const RenderSettings& s = c.settings();
        const auto pipeline = LightPipeline(s.lighting.pipeline);
        const RenderStats stats = c.render().stats();
        const Image8& image = c.render().capturedDisplay();
        row.metrics = {{"lights", double(count)},
                       {"frame_ms", row.gpuTotalMedianMs},
                       {"lights_per_pixel", stats.lightsPerPixel},
                       {"overflow_cells", double(stats.lightOverflowCells)},
                       {"list_capacity", double(stats.lightListCapacity)}};
        if (pipeline == LightPipeline::Forward) mForward[count] = image;
        if (auto f = mForward.find(count); f != mForward.end()) {
            const DisplayDifference d = displayDifference(image, f->second);
            row.metrics.push_back({"max_diff_vs_forward", double(d.maxDiff)});
            row.metrics.push_back({"within_1_vs_forward", d.within1});
        }
        mTimes[count][pipeline] = row.gpuTotalMedianMs;
        if (count <= kTruthLimit) return scoreAgainstTruth(c, view, count, row);
        return {};
    }
    std::string skipReason(BenchContext& c) const override {
        const RenderSettings& s = c.settings();
        if (s.lighting.pipeline == int(LightPipeline::Forward) && mSkipForward && s.lights.count > int(kForwardLimitOnCpu))
            return "forward with " + std::to_string(s.lights.count) + " lights takes minutes a frame on a CPU";
        return {};
    }
    void tearDown(BenchContext& c) override {
        writeProfile(c);
        mRig.tearDown(c);
        mForward.clear();
        mTimes.clear();
        mTruths.clear();
    }
    ChartSpec chart() const override {
        return {.xLabel = "point and spot lights",
                .xMetric = "lights",
                .yMetric = "frame_ms",
                .yLabel = "GPU ms per frame (median)",
                .title = "Light pipelines: frame time against light count",
                .logY = true,
                .logX = true,
                .seriesKey = "render.pipeline"};
    }

private:
    // The frame's HDR image against its path-traced truth (traced once per light count: every
    // pipeline draws the same scene), over the pixels where both show a surface.
    Status scoreAgainstTruth(BenchContext& c, const SceneView& view, uint32_t count, BenchRow& row) {
        const ImageF engine = c.render().capturedHdr();
        LightsTruth* t = nullptr;
        if (auto it = mTruths.find(count); it != mTruths.end()) {
            t = &it->second;
        } else {
            auto scene = referenceSceneOf(c.scene(), view, c.settings());
            if (!scene) return Error{"lights: " + scene.error().message};
            scene->sun.angularDiameterDeg = c.settings().sun.angularDiameterDeg;
            auto tracer = PathTracer::create(*scene);
            if (!tracer) return tracer.error();
            const bool quick = c.options().quick;
            PathTracerOptions options{.width = c.width(), .height = c.height()};
            if (c.settings().sky.enabled) {
                auto sky = skyEnvironment(view, c.settings(), quick ? quickSkyEnvironmentOptions() : SkyEnvironmentOptions{});
                if (!sky) return Error{"lights: " + sky.error().message};
                options.environment = *sky;
            }
            LightsTruth made{.tracer = std::move(*tracer)};
            made.truth = AdaptiveTruth(*made.tracer, options, quick ? kTruthSppQuick : kTruthSpp,
                                       quick ? kTruthSppQuickMax : kTruthSppMax, {&mCache, &*scene});
            const PathTracedImage& image = made.truth.image();
            made.surfaces.assign(size_t(c.width()) * c.height(), 0);
            for (size_t i = 0; i < made.surfaces.size(); ++i)
                made.surfaces[i] = image.mean.rgba[i * 4 + 3] > 0.999f && engine.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
            t = &mTruths.emplace(count, std::move(made)).first->second;
        }
        const AdaptiveTruth::Score score = t->truth.refine(
            [&](const PathTracedImage& image) { return metrics::rmse(engine, image.mean, t->surfaces); }, t->surfaces);
        const ImageF& truth = t->truth.image().mean;
        row.metrics.push_back({"truth_rmse_hdr", score.error});
        row.metrics.push_back({"truth_psnr_hdr", metrics::psnr(engine, truth, metrics::brightestChannel(truth, t->surfaces), t->surfaces)});
        row.metrics.push_back({"truth_noise_rms", score.noise});
        row.metrics.push_back({"truth_noise_over_error", score.ratio()});
        row.metrics.push_back({"noise_ok", score.noiseOk ? 1.0 : 0.0});
        row.metrics.push_back({"truth_spp", double(score.samples)});
        return {};
    }

    // The fastest pipeline at each measured count; a switch between counts a and b happens at
    // their geometric mean.
    void writeProfile(BenchContext& c) const {
        if (mTimes.empty()) return;
        std::string device = c.render().deviceName();
        device = device.substr(0, device.find(" ("));
        LightingProfile profile;
        profile.device = device;
        uint32_t previous = 0;
        for (const auto& [count, times] : mTimes) {
            LightPipeline best = LightPipeline::Forward;
            double bestMs = 1e300;
            for (const auto& [p, ms] : times)
                if (ms > 0 && ms < bestMs) {
                    bestMs = ms;
                    best = p;
                }
            if (!profile.rules.empty() && profile.rules.back().pipeline == best) {
                profile.rules.back().maxLights = count;
            } else {
                if (!profile.rules.empty())
                    profile.rules.back().maxLights = uint32_t(std::sqrt(double(previous) * double(count)));
                profile.rules.push_back({count, best});
            }
            previous = count;
        }
        profile.rules.back().maxLights = UINT32_MAX;
        const std::string path = c.options().outDir + "/lights-profile.json";
        std::ofstream out(path);
        out << serializeLightingProfiles({profile});
        if (out) std::printf("penumbra: wrote %s (render.pipeline=auto rules for %s)\n", path.c_str(), device.c_str());
    }

    LightsSceneRig mRig;
    bool mSkipForward = false;
    std::map<uint32_t, Image8> mForward;
    std::map<uint32_t, std::map<LightPipeline, double>> mTimes;
    ReferenceCache mCache{defaultReferenceCacheFolder()}; // truths traced once, across runs
    std::map<uint32_t, LightsTruth> mTruths;
};

} // namespace

std::unique_ptr<Experiment> makeLightsExperiment() { return std::make_unique<LightsExperiment>(); }

} // namespace penumbra
