// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Gerstner.h"
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/Material.h"
#include "penumbra/render/RenderSettings.h"
#include "scene/LoadedScene.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

class RenderContext;

struct DemoSceneInfo {
    const char* name;
    const char* description;
};
std::vector<DemoSceneInfo> demoScenes();

// Builds a built-in scene; an unknown name is an error listing the scenes. `water` (optional)
// is the live water state floating objects follow; it must outlive the scene.
Result<LoadedScene> buildDemoScene(const std::string& name, HierarchyContext& scene, RenderContext& render,
                                   const WaterSettings* water = nullptr);
// Points the sun entity at the given direction (toward the sun) with the given light values.
void aimSun(HierarchyContext& scene, Entity sun, glm::vec3 toSun, glm::vec3 color, float intensity);

} // namespace penumbra
