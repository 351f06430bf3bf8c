// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ModelData.h"
#include "penumbra/core/Result.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/Material.h"
#include "scene/LoadedScene.h"

#include <memory>
#include <string>
#include <vector>

namespace penumbra {

class RenderContext;

// The GPU material for a glTF metallic-roughness material, without its textures (the caller
// attaches them): the PBR factors, their Blinn-Phong equivalent, emission, alpha mode and sides.
MaterialDesc modelMaterialDesc(const ModelMaterial& material);

// Builds `model`'s nodes as entities: one per node with its name, local transform and parent
// (the model's roots under `parent`, or roots when it is null), one mesh per primitive, a child
// entity per primitive for meshes of several. Every entity gets a SceneModelNode; drawn ones
// also a Render and a SceneModelPrimitive. What it creates is appended to `out`'s entities,
// meshes, materials and textures; `nodes` (optional) gets the entity of every node in order.
// Errors start with "model '<nameForErrors>': "; on failure everything created is released and
// `out`, `scene` and `render` are as before.
Status instantiateModelNodes(std::shared_ptr<const Model> model, const std::string& nameForErrors, Entity parent,
                             HierarchyContext& scene, RenderContext& render, LoadedScene& out,
                             std::vector<Entity>* nodes = nullptr);

} // namespace penumbra
