// SPDX-License-Identifier: MIT
#include "app/ReferencePreview.h"

#include "bench/SceneReference.h"
#include "bench/SkyEnvironment.h"
#include "reference/ErrorHeatMap.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace penumbra {
namespace {

float srgbToLinear(uint8_t v) {
    const float s = float(v) / 255.0f;
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

// The heat map as linear values that the post pass, with exposure, tone mapping and grading off,
// writes back as the same sRGB codes.
ImageF linearOf(const Image8& image) {
    ImageF out{image.width, image.height, std::vector<float>(image.rgba.size())};
    for (size_t i = 0; i < image.rgba.size(); ++i) out.rgba[i] = i % 4 == 3 ? 1.0f : srgbToLinear(image.rgba[i]);
    return out;
}

} // namespace

RenderSettings ReferencePreview::beforeFrame(const ReferenceRequest& request, RenderContext& render,
                                             const RenderSettings& settings, CaptureRequest& capture) {
    if (request.cancel) mTrace.cancel();
    if (request.show) mDisplay = *request.show;
    if (request.start) {
        mPendingStart = std::max(request.samples, 1u);
        capture.hdr = true;
    }
    show(render);
    RenderSettings out = settings;
    if (mShown == ReferenceDisplay::Error) {
        out.post.exposureEv = 0.0f;
        out.camera.mode = int(ExposureMode::Manual);
        out.exposure.enabled = false;
        out.post.toneMapper = int(ToneMapper::None);
        out.post.hueShiftDeg = 0.0f;
        out.post.saturation = 1.0f;
        out.post.value = 1.0f;
        out.post.nanView = false;
    }
    return out;
}

void ReferencePreview::show(RenderContext& render) {
    // The frame a trace starts from is the engine's own image.
    const ReferenceDisplay want = mPendingStart ? ReferenceDisplay::Engine : mDisplay;
    const uint64_t version = mTrace.version();
    if (want == mShown && (want == ReferenceDisplay::Engine || version == mShownVersion)) return;
    switch (want) {
    case ReferenceDisplay::Engine: render.setHdrOverride({}); break;
    case ReferenceDisplay::Reference: render.setHdrOverride(mTrace.image().mean); break;
    case ReferenceDisplay::Error: render.setHdrOverride(linearOf(errorMap())); break;
    }
    mShown = want;
    mShownVersion = version;
}

void ReferencePreview::afterFrame(RenderContext& render, HierarchyContext& scene, const SceneView& view,
                                  const RenderSettings& settings) {
    const glm::mat4 viewProj = view.proj * view.view;
    const uint32_t width = render.targetWidth(), height = render.targetHeight();
    if (!mPendingStart) {
        if (mTraced) mStale = viewProj != mViewProj || width != mWidth || height != mHeight;
        return;
    }
    const uint32_t samples = *mPendingStart;
    mPendingStart.reset();
    mTrace.cancel();
    mError.clear();
    mEngine = render.capturedHdr();
    auto reference = referenceSceneOf(scene, view, settings);
    if (!reference) {
        mError = reference.error().message;
        return;
    }
    reference->sun.angularDiameterDeg = settings.sun.angularDiameterDeg;
    // One core stays with the UI and the renderer.
    const uint32_t threads = std::max(1u, std::thread::hardware_concurrency() - 1);
    // Lit by the sky the engine draws, as `--bench reference` does; its table is built on the
    // trace's thread (seconds the first time, then from the cache).
    ReferenceTrace::Prepare prepare;
    if (settings.sky.enabled)
        prepare = [view, settings](PathTracerOptions& options) -> Status {
            auto sky = skyEnvironment(view, settings);
            if (!sky) return sky.error();
            options.environment = *sky;
            return {};
        };
    mTrace.start(std::move(*reference), {.width = width, .height = height, .threads = threads}, samples,
                 std::move(prepare));
    mViewProj = viewProj;
    mWidth = width;
    mHeight = height;
    mStale = false;
    mTraced = true;
    mSkyLit = settings.sky.enabled;
}

void ReferencePreview::reset(RenderContext& render) {
    mTrace.clear();
    mDisplay = ReferenceDisplay::Engine;
    mPendingStart.reset();
    mTraced = mStale = false;
    mError.clear();
    mEngine = {};
    show(render);
}

ReferenceStatus ReferencePreview::status() const {
    ReferenceStatus s{.progress = mTrace.progress(), .display = mDisplay, .traced = mTraced, .stale = mStale};
    if (!mError.empty()) s.progress.error = mError;
    return s;
}

Image8 ReferencePreview::errorMap() const {
    const PathTracedImage truth = mTrace.image();
    const ImageF& engine = mEngine;
    if (truth.mean.rgba.empty() || engine.width != truth.mean.width || engine.height != truth.mean.height) return {};
    // Every pixel when the truth is lit by (and shows) the engine's sky; else where both show a
    // surface, since the truth's uniform sky is not the engine's.
    metrics::PixelMask mask(size_t(engine.width) * engine.height, 1);
    if (!mSkyLit)
        for (size_t i = 0; i < mask.size(); ++i)
            mask[i] = truth.mean.rgba[i * 4 + 3] > 0.999f && engine.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
    return errorHeatMap(engine, truth.mean, mask);
}

} // namespace penumbra
