// SPDX-License-Identifier: MIT
#pragma once
#include "scene/LoadedScene.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/HierarchyContext.h"

#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// The live scene as a scene file describes it, for saving what the editor changed.
// Entities: every entity in `scene` except loaded.camera, loaded.sun and their descendants
// (the loader recreates those two). Order: as in loaded.entities, then the others in hierarchy
// pre-order, each parent moved before its children where an edit reordered them.
// Per entity: Name, parent, Transform (rotationDegrees while SceneRotationDegrees is valid, else
// the quaternion), ScenePrimitive, SceneModel, Render::castShadows and the material.
// Materials: one per distinct Render::material handle that has a SceneMaterial, ordered by the
// handle's place in loaded.materials; Render without SceneMaterial gets "material" -1 (the
// default material). What cannot be written lands in `warnings`, one line per entity: a Render
// mesh that was not made from a primitive (built-in C++ scenes, glTF nodes) is dropped, and
// the entity is written with its transform only.
// Light and Camera components are written (not those of loaded.camera and loaded.sun). An entity
// with a SceneModel is written with its model path and, for each of its SceneModelNode
// descendants whose transform, material, Render or castShadows differ from what the model made,
// one override; those descendants are not written as entities, and any other entity placed under
// one of them is written under the model's entity instead. A relative model path is kept when it
// names the same file from `saveDir` (the folder the file goes to; empty: as loaded), else the
// resolved path is written.
SceneDescription describeScene(const LoadedScene& loaded, const HierarchyContext& scene,
                               const CameraDescription& camera,
                               std::vector<std::pair<std::string, std::string>> settings,
                               const std::string& saveDir = {});

} // namespace penumbra
