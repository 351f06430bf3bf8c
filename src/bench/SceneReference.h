// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/Material.h"
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "reference/ReferenceScene.h"

namespace penumbra {

// The live scene as the CPU reference renderer sees it: every drawn entity's primitive mesh
// (rebuilt from its ScenePrimitive, as the scene loader built the GPU mesh) at its world matrix
// with its scene-file material, the view's sun, point and spot lights, camera and the ambient
// light of `settings`. An error names the first entity the reference cannot stand for (a mesh
// not made from a primitive, a textured, blended or masked material).
// The sun's colour where the scene is: through the atmosphere's transmittance under the physical
// sky (as RenderContext lights it), unfiltered under the gradient.
glm::vec3 sunColorAtGround(const SceneView& view, const RenderSettings& settings);

// A material as the reference shades it under settings.material.model.
ReferenceMaterial referenceMaterial(const MaterialDescription& m, const RenderSettings& settings);
ReferenceMaterial referenceMaterial(const MaterialDesc& m, const RenderSettings& settings);

Result<ReferenceScene> referenceSceneOf(HierarchyContext& scene, const SceneView& view,
                                        const RenderSettings& settings);

} // namespace penumbra
