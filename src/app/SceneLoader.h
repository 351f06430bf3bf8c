// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/core/SceneDescription.h"

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

class RenderContext;

// A loaded scene plus where it came from, so the editor can save it back.
struct SceneSource {
    std::string path;                       // the .json file, or empty for built-in scenes
    std::optional<SceneDescription> description;
};

// Opens `nameOrPath`: a .json scene file, a scene name from resources/scenes/, or a built-in
// C++ scene. `water` is the live water state floating objects of built-in scenes follow. Scene settings are applied through the registry (all or none). On failure nothing
// changes: neither the hierarchy, the GPU resources, nor the settings.
Result<LoadedScene> loadScene(const std::string& nameOrPath, HierarchyContext& scene, RenderContext& render,
                              ParameterRegistry& registry, Log& log, SceneSource& source, const WaterSettings* water = nullptr);

// Names of resources/scenes/*.json and of the built-in scenes, without duplicates.
std::vector<std::string> availableScenes();

} // namespace penumbra
