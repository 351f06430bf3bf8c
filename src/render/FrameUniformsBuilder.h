// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/LightPlan.h"
#include "render/ShadowCascades.h"
#include "render/passes/ShadowPass.h"

#include "interop.h"

#include <cstdint>

namespace penumbra {

// Identity of what a shadow map shows: light matrix, resolution and every caster's mesh and
// world matrix (FNV-1a over the raw bits). Never 0.
uint64_t shadowMapKey(const SceneView& view, const glm::mat4& lightViewProj, uint32_t resolution);

// The frame's uniform block (set 0, binding 0) from the view, the settings and the light plan.
gpu::FrameUniforms makeFrameUniforms(const SceneView& view, const RenderSettings& s, const ShadowPass::LightFit& light,
                                     uint32_t shadowResolution, bool shadowsOn, VkExtent2D extent,
                                     const LightPlan& plan, uint32_t cellCapacity);

// The cascade fields of the frame's block: the cascades of `set` (world space) drawn with the
// camera at cameraPosition, or with one cascade the base map (lightViewProj) as cascade 0.
void setCascadeUniforms(gpu::FrameUniforms& u, const CascadeSet& set, const ShadowSettings& s,
                        glm::vec3 cameraPosition, float nearPlane, uint32_t resolution);

// The water block (set 0, binding 3): the Gerstner terms after steepness scaling and clamping.
gpu::WaterUniforms makeWaterUniforms(const WaterSettings& w);

} // namespace penumbra
