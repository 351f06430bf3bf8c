// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ResourceHandles.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderSettings.h"

#include <glm/glm.hpp>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

class RenderContext;

// What a built scene owns, so that switching scenes releases exactly it.
struct LoadedScene {
    std::string name;
    Entity camera;
    Entity sun;
    std::vector<Entity> entities;
    std::vector<MeshHandle> meshes;
    std::vector<MaterialHandle> materials;
    std::vector<TextureHandle> textures;
    // Parameter settings of a built-in scene (key, value), applied after it is built.
    std::vector<std::pair<std::string, std::string>> settings;
    // The scene file's accuracy budget (quality.auto).
    std::optional<QualityBudget> quality;
    // Scenes that follow live settings (the `lights` scene's light count): `update` runs every
    // frame before transforms are updated; `release` undoes what it created.
    std::function<void(HierarchyContext&, const RenderSettings&, double time)> update;
    std::function<void(HierarchyContext&)> release;
    glm::vec3 focus{0.0f};
    // World bounds of a loaded model's geometry (instantiateModel); zero for other scenes.
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
    float distance = 10.0f;
    float yawDeg = 40.0f;
    float pitchDeg = -25.0f;
    float farPlane = 0.0f; // the camera's far plane; 0 keeps Camera's default
};

// Runs `release`, destroys the entities, materials, textures and meshes `loaded` lists, and
// resets it.
void releaseScene(LoadedScene& loaded, HierarchyContext& scene, RenderContext& render);
// Adds the scene's "Camera" and "Sun" entities (transforms filled in later by the camera
// controller and aimSun()).
void addCameraAndSun(HierarchyContext& scene, LoadedScene& loaded);

} // namespace penumbra
