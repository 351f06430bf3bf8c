// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/SceneView.h"

namespace penumbra {

class RenderContext;

// Builds the frame's SceneView from the hierarchy: the camera entity's world transform and
// Camera component, the first directional Light (its Transform's -Z axis points away from the
// sun, i.e. the light shines along -Z), every Render component with its world matrix, and the
// world bounds of all drawn meshes. Call after updateTransforms().
SceneView extractSceneView(HierarchyContext& scene, Entity camera, float aspect, const RenderContext& render,
                           double time);

// Vulkan projection: depth 0..1, Y flipped so +Y is up on screen.
glm::mat4 vulkanPerspective(float verticalFovRad, float aspect, float nearPlane, float farPlane);

} // namespace penumbra
