// SPDX-License-Identifier: MIT
#include "render/LightPlan.h"

#include "interop.h"

namespace penumbra {

LightPlan planLights(LightPipeline requested, uint32_t lightCount, const LightingProfile& profile, uint32_t width,
                     uint32_t height) {
    LightPlan plan;
    plan.pipeline = requested;
    if (requested == LightPipeline::Auto)
        plan.pipeline = lightCount == 0 ? LightPipeline::Forward : profile.choose(lightCount);
    const uint32_t all = lightCount == 0 ? PENUMBRA_LIGHTS_NONE : PENUMBRA_LIGHTS_ALL;
    plan.opaqueMode = plan.blendedMode = all;
    switch (plan.pipeline) {
    case LightPipeline::Deferred: // shades from the Forward+ tile lists
        plan.deferredMode = all;
        if (lightCount <= kUntiledDeferredLights) break;
        plan.deferredMode = PENUMBRA_LIGHTS_TILES;
        [[fallthrough]];
    case LightPipeline::ForwardPlus:
        if (plan.pipeline == LightPipeline::ForwardPlus) plan.opaqueMode = PENUMBRA_LIGHTS_TILES;
        plan.cellsX = (width + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE;
        plan.cellsY = (height + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE;
        plan.cells = plan.cellsX * plan.cellsY;
        break;
    case LightPipeline::Clustered:
        plan.opaqueMode = plan.blendedMode = PENUMBRA_LIGHTS_CLUSTERS;
        plan.cellsX = PENUMBRA_CLUSTERS_X;
        plan.cellsY = PENUMBRA_CLUSTERS_Y;
        plan.cells = PENUMBRA_CLUSTERS_X * PENUMBRA_CLUSTERS_Y * PENUMBRA_CLUSTERS_Z;
        break;
    default: break;
    }
    return plan;
}

} // namespace penumbra
