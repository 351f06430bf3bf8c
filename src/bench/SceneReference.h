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

// The live scene as the CPU references see it: every drawn entity's mesh at its world matrix —
// a scene file's primitive rebuilt from its ScenePrimitive (as the scene loader built the GPU
// mesh) with its scene-file material (opacity, blend and mask included), or a glTF primitive
// from its SceneModelPrimitive with the model's material and textures (the decoded images the
// GPU got) — the view's sun, point and spot lights, camera and the ambient light of `settings`.
// An error names the first entity the reference cannot stand for (a mesh made neither way, a
// texture whose texels were not kept).
// The sun's colour where the scene is: through the atmosphere's transmittance under the physical
// sky (as RenderContext lights it), unfiltered under the gradient.
glm::vec3 sunColorAtGround(const SceneView& view, const RenderSettings& settings);

// A material as the reference shades it under settings.material.model.
ReferenceMaterial referenceMaterial(const MaterialDescription& m, const RenderSettings& settings);
ReferenceMaterial referenceMaterial(const MaterialDesc& m, const RenderSettings& settings);

Result<ReferenceScene> referenceSceneOf(HierarchyContext& scene, const SceneView& view,
                                        const RenderSettings& settings);

} // namespace penumbra
