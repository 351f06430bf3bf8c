// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/LightingProfile.h"

#include <cstdint>

namespace penumbra {

// What one frame runs for its point and spot lights.
struct LightPlan {
    LightPipeline pipeline = LightPipeline::Forward; // never Auto
    uint32_t opaqueMode = 0;   // PENUMBRA_LIGHTS_* of opaque scene.frag materials in the scene pass
    uint32_t blendedMode = 0;  // of the other scene.frag materials (blended ones see no depth pre-pass)
    uint32_t deferredMode = 0; // of the deferred lighting pass: TILES, or ALL / NONE for few lights
    uint32_t cellsX = 0, cellsY = 0, cells = 0; // the light grid, when the pipeline fills one
};

// Deferred shading without tiles up to this many lights: on lavapipe the cull pass costs more
// than its lists save, each pixel's range tests being cheap (sumLocalLights). 1280x720, `lights`
// scene, alternated: untiled 4-6 ms faster at 8 and 16 lights, 2-3 ms at 32, 7-10 ms slower at 64.
inline constexpr uint32_t kUntiledDeferredLights = 32;

// Auto is resolved by the profile (a scene without point or spot lights runs plain forward).
LightPlan planLights(LightPipeline requested, uint32_t lightCount, const LightingProfile& profile, uint32_t width,
                     uint32_t height);

} // namespace penumbra
