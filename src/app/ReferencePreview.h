// SPDX-License-Identifier: MIT
#pragma once
#include "app/ReferenceTrace.h"
#include "penumbra/core/Image.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace penumbra {

// The editor's ground-truth preview: traces the current view in the background (ReferenceTrace)
// and shows the engine's image, the reference, or the error map between them in the viewport,
// through RenderContext::setHdrOverride so the reference is exposed and tone mapped as the engine's
// image is. The error map is the relative luminance error against the engine's HDR image of the
// frame the trace started from (ErrorHeatMap.h), shown with exposure and tone mapping off.
// Call beforeFrame() and afterFrame() around each RenderContext::renderFrame().
class ReferencePreview {
public:
    // Applies `request`; returns the settings to draw this frame with and adds to `capture` what the
    // frame must read back (the engine's HDR image when a trace starts from it).
    RenderSettings beforeFrame(const ReferenceRequest& request, RenderContext& render, const RenderSettings& settings,
                               CaptureRequest& capture);
    // Starts the trace asked for in beforeFrame from the frame just drawn.
    void afterFrame(RenderContext& render, HierarchyContext& scene, const SceneView& view, const RenderSettings& settings);
    // A new scene: cancels the trace, forgets it and shows the engine's image.
    void reset(RenderContext& render);
    ReferenceStatus status() const;
    ReferenceDisplay display() const { return mDisplay; }
    // The accumulated reference (empty before the first batch).
    PathTracedImage reference() const { return mTrace.image(); }
    const ImageF& engineImage() const { return mEngine; }
    // The heat map of the engine image against the reference as shown, sRGB (empty without both).
    Image8 errorMap() const;

private:
    void show(RenderContext& render);

    ReferenceTrace mTrace;
    ReferenceDisplay mDisplay = ReferenceDisplay::Engine;
    ImageF mEngine;              // the engine's HDR image at the trace's start
    glm::mat4 mViewProj{0.0f};   // the view the trace started from
    uint32_t mWidth = 0, mHeight = 0;
    bool mStale = false;
    bool mTraced = false;
    bool mSkyLit = false; // the truth is lit by the engine's sky (and draws it)
    std::string mError; // why the last start failed
    std::optional<uint32_t> mPendingStart; // samples of a trace to start after this frame
    // What setHdrOverride() holds now: the display and the trace version it came from.
    ReferenceDisplay mShown = ReferenceDisplay::Engine;
    uint64_t mShownVersion = 0;
};

} // namespace penumbra
