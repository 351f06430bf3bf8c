// SPDX-License-Identifier: MIT
#pragma once
#include "app/SettingsBinding.h"
#include "bench/BenchTypes.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"

#include <string>

namespace penumbra {

// Everything an experiment needs: the headless RenderContext, a scene, the settings and the
// frame-timing loop. Settings are reset to defaults before every case.
class BenchContext {
public:
    BenchContext(Log& log, RenderContext& render, const BenchOptions& options);

    Log& log() { return mLog; }
    RenderContext& render() { return mRender; }
    HierarchyContext& scene() { return mScene; }
    RenderSettings& settings() { return mSettings; }
    ParameterRegistry& registry() { return mRegistry; }
    const BenchOptions& options() const { return mOptions; }
    uint32_t width() const { return mRender.targetWidth(); }
    uint32_t height() const { return mRender.targetHeight(); }

    // Applies a case: registry keys go through ParameterRegistry::set; "x.*" keys are kept for
    // the experiment (caseValue()).
    Status applyCase(const std::vector<std::pair<std::string, std::string>>& settings);
    // Sets one more parameter on top of the case (a scene's own settings, say).
    Status set(const std::string& key, const std::string& value) { return mRegistry.set(key, value); }
    std::string caseValue(const std::string& key, const std::string& fallback = {}) const;
    float caseFloat(const std::string& key, float fallback) const;

    // Warm-up, then the measured frames; fills the row's timings (median and p95 per pass and in
    // total, CPU record+submit+wait). A last frame with `capture` follows, outside the figures.
    SceneView measure(Entity camera, BenchRow& row, const CaptureRequest& capture, double time = 0.0);
    SceneView view(Entity camera, double time);

private:
    Log& mLog;
    RenderContext& mRender;
    BenchOptions mOptions;
    HierarchyContext mScene;
    RenderSettings mSettings;
    CameraSettings mCamera;
    ParameterRegistry mRegistry;
    std::vector<std::pair<std::string, std::string>> mCase;
};

} // namespace penumbra
