// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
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
SceneDescription describeScene(const LoadedScene& loaded, const HierarchyContext& scene,
                               const CameraDescription& camera,
                               std::vector<std::pair<std::string, std::string>> settings);

} // namespace penumbra
