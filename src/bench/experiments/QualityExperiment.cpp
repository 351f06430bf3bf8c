// SPDX-License-Identifier: MIT
// quality: one scene (--scene, default `default`) under shadow-map resolution x filter, each
// priced by its GPU frame time and scored twice: against the CPU reference renderer with the
// engine's hard sun (shadow misclassification, linear HDR PSNR over the pixels the scene covers:
// the profile's and the budgets' measures), and against the path-traced ground truth with the
// disc sun of sun.angularDiameter (the same two measures plus the RMSE of the shadow term
// against the disc's visible share, and the truth's own noise). Textured, masked and blended
// glTF scenes (`models`) are traced too. With --save-profile the rows become this device's
// quality profile for the scene, from which quality.auto picks the cheapest setting that meets
// the scene's budget. The shadow pass is rendered and timed every frame (the price of a moving
// sun or moving casters; a static scene caches its map).
#include "app/QualityProfile.h"
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/BenchScene.h"
#include "bench/BenchReport.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "penumbra/hierarchy/Components.h"
#include "reference/ImageMetrics.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kLitThreshold = 0.5f; // a filtered shadow factor at or above it counts as lit
// The ground truth's samples: rays over the sun's disc per pixel, and paths per pixel.
constexpr uint32_t kDiscSamples = 128, kDiscSamplesQuick = 32;
// The truth starts at these samples per pixel and is refined per row up to the cap until it
// meets the noise rule for that row's error (noise_ok).
constexpr uint32_t kTruthSpp = 32, kTruthSppQuick = 4, kTruthSppMax = 512, kTruthSppQuickMax = 16;

class QualityExperiment final : public Experiment {
public:
    std::string name() const override { return "quality"; }
    std::string description() const override {
        return "one scene (--scene): shadow resolution x filter against the reference; --save-profile feeds quality.auto";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        const std::vector<std::string> resolutions = quick ? std::vector<std::string>{"512", "2048"}
                                                           : std::vector<std::string>{"512", "1024", "2048", "4096"};
        const std::vector<std::string> filters = quick ? std::vector<std::string>{"hard", "pcf3x3"}
                                                       : std::vector<std::string>{"hard", "pcf3x3", "pcf5x5", "poisson"};
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const auto& r : resolutions)
            for (const auto& f : filters) out.push_back({{"shadow.resolution", r}, {"shadow.filter", f}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto scene = loadBenchScene(c);
        if (!scene) return scene.error();
        mBench = std::move(*scene);
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        // The case's keys over the scene's own settings; shadows priced every frame.
        applySceneSettings(c, mBench);
        RenderSettings& settings = c.settings();
        settings.shadow.cacheStatic = false;
        // The references light with a constant ambient, not the sky's image (ReferenceScene).
        settings.ibl.enabled = false;
        const SceneView view = c.measure(mBench.loaded.camera, row, {.hdr = true});
        const ImageF hdr = c.render().capturedHdr();
        const int debugView = settings.debugView;
        settings.debugView = int(DebugView::ShadowFactor);
        const bool drawn = c.render().renderFrame(view, settings, {.hdr = true});
        settings.debugView = debugView;
        if (!drawn || hdr.rgba.empty()) return Error{"quality: the frame could not be rendered"};
        const ImageF gpuFactor = c.render().capturedHdr();
        const std::vector<uint8_t> gpuLit = metrics::litMask(gpuFactor, kLitThreshold);
        if (Status s = updateReference(c, view); !s) return s;
        const metrics::PixelMask& mask = mAovs.hit;
        const AdaptiveTruth::Score score = mTruth.refine(
            [&](const PathTracedImage& truth) { return metrics::rmse(hdr, truth.mean, mTruthMask); }, mTruthMask);
        const double softRmse = metrics::rmse(gpuFactor, mDiscVisibility, mTruthMask);
        const double softNoise = visibilityNoiseRms(mDiscVisibility, mDiscSamples, mTruthMask);
        row.metrics = {{"misclassification", metrics::shadowMisclassification(mAovs.lit, gpuLit, mask)},
                       {"psnr_hdr", metrics::psnr(hdr, mReferenceHdr, mPeak, mask)},
                       // The PSNR's peak (the hard reference's brightest channel) and the RMSE under it.
                       {"psnr_peak", mPeak},
                       {"rmse_hdr", metrics::rmse(hdr, mReferenceHdr, mask)},
                       {"disc_misclassification", metrics::shadowMisclassification(mDiscLit, gpuLit, mTruthMask)},
                       {"disc_soft_rmse", softRmse},
                       {"disc_psnr_hdr", metrics::psnr(hdr, mTruth.image().mean, mTruthPeak, mTruthMask)},
                       {"disc_rmse_hdr", score.error},
                       {"disc_truth_noise_rms", score.noise},
                       {"disc_truth_spp", double(score.samples)},
                       {"disc_soft_noise_rms", softNoise},
                       // 1: both truths (the image's and the disc's share) meet the noise rule
                       // for this row's errors; 0: a cap was hit, and the row's disc scores are
                       // upper bounds.
                       {"noise_ok", score.noiseOk && softNoise < kNoiseRule * softRmse ? 1.0 : 0.0}};
        return {};
    }
    Status finish(BenchContext& c, const std::vector<BenchRow>& rows) override {
        if (!c.options().saveProfile) return {};
        SceneQualityProfile profile{.device = c.render().deviceName(),
                                    .scene = mBench.loaded.name,
                                    .date = benchDate(),
                                    .width = c.width(),
                                    .height = c.height()};
        for (const BenchRow& r : rows)
            profile.choices.push_back({.settings = r.settings,
                                       .gpuMs = r.gpuTotalMedianMs,
                                       .misclassification = r.metric("misclassification"),
                                       .psnrDb = r.metric("psnr_hdr")});
        const std::string path =
            c.options().profilePath.empty() ? installedQualityProfilePath() : c.options().profilePath;
        if (Status s = saveQualityProfile(path, profile); !s) return s;
        std::printf("wrote the quality profile of '%s' on %s to %s\n", mBench.loaded.name.c_str(), profile.device.c_str(),
                    path.c_str());
        return {};
    }
    void tearDown(BenchContext& c) override {
        releaseScene(mBench.loaded, c.scene(), c.render());
        mReference.reset();
        mTruth = AdaptiveTruth{};
        mTracer.reset();
    }
    ChartSpec chart() const override {
        return {.yMetric = "misclassification",
                .yLabel = "misclassified pixels (GPU lit/shadowed vs ray-traced), fraction",
                .title = "One scene: shadow settings, cost against misclassification",
                .logY = true};
    }

private:
    // The reference depends on the view and the sun, not on the case: traced once.
    Status updateReference(BenchContext& c, const SceneView& view) {
        if (mReference) return {};
        auto scene = referenceSceneOf(c.scene(), view, c.settings());
        if (!scene) return Error{"quality: scene '" + mBench.loaded.name + "': " + scene.error().message};
        mReference = std::make_unique<ReferenceRenderer>(*scene);
        mReferenceHdr = mReference->render(c.width(), c.height());
        mAovs = mReference->renderAovs(c.width(), c.height());
        mPeak = metrics::brightestChannel(mReferenceHdr, mAovs.hit);

        // The ground truth: the disc sun, the ambient light as a uniform sky, bounces.
        scene->sun.angularDiameterDeg = c.settings().sun.angularDiameterDeg;
        auto tracer = PathTracer::create(*scene);
        if (!tracer) return Error{"quality: scene '" + mBench.loaded.name + "': " + tracer.error().message};
        mTracer = std::move(*tracer);
        const bool quick = c.options().quick;
        const PathTracerOptions options{.width = c.width(), .height = c.height()};
        mDiscSamples = quick ? kDiscSamplesQuick : kDiscSamples;
        mDiscVisibility = mTracer->sunVisibility(options, mDiscSamples);
        mDiscLit = metrics::litMask(mDiscVisibility, kLitThreshold);
        mTruth = AdaptiveTruth(*mTracer, options, quick ? kTruthSppQuick : kTruthSpp, quick ? kTruthSppQuickMax : kTruthSppMax,
                               {&mCache, &*scene});
        // Pixels where the truth's camera rays all hit (the engine's sky is not part of it).
        const ImageF& mean = mTruth.image().mean;
        mTruthMask.assign(size_t(c.width()) * c.height(), 0);
        for (size_t i = 0; i < mTruthMask.size(); ++i) mTruthMask[i] = mean.rgba[i * 4 + 3] > 0.999f && mAovs.hit[i] ? 1 : 0;
        mTruthPeak = metrics::brightestChannel(mean, mTruthMask);
        return {};
    }

    BenchScene mBench;
    std::unique_ptr<ReferenceRenderer> mReference;
    ImageF mReferenceHdr;
    ReferenceAovs mAovs;
    double mPeak = 1.0;
    ImageF mDiscVisibility;          // the disc sun's visible share per pixel
    std::vector<uint8_t> mDiscLit;   // visibility >= kLitThreshold
    uint32_t mDiscSamples = kDiscSamples;
    std::unique_ptr<PathTracer> mTracer;
    ReferenceCache mCache{defaultReferenceCacheFolder()}; // truths traced once, across runs
    AdaptiveTruth mTruth;            // refined per row until it meets the noise rule (or its cap)
    metrics::PixelMask mTruthMask;
    double mTruthPeak = 1.0;
};

} // namespace

std::unique_ptr<Experiment> makeQualityExperiment() { return std::make_unique<QualityExperiment>(); }

} // namespace penumbra
