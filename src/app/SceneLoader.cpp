// SPDX-License-Identifier: MIT
#include "app/SceneLoader.h"

#include "app/ModelInstantiator.h"
#include "core/Paths.h"
#include "penumbra/render/RenderContext.h"
#include "scene/SceneFile.h"
#include "scene/SceneInstantiator.h"
#include "scene/SceneSettings.h"

#include <algorithm>
#include <filesystem>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    std::string tail = s.substr(s.size() - suffix.size());
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return tail == suffix;
}

std::string sceneDir() { return resourceDir() + "/scenes"; }

Result<LoadedScene> loadJson(const std::string& path, HierarchyContext& scene, RenderContext& render,
                             ParameterRegistry& registry, Log& log, SceneSource& source) {
    auto description = loadSceneFile(path);
    if (!description) return description.error();
    for (const std::string& w : description->warnings) log.warn("scene", w);
    // applySceneSettings applies all settings or none; the caller restores them if what follows fails.
    if (Status s = applySceneSettings(*description, registry, path); !s) return s.error();
    std::vector<TextureHandle> textures;
    auto loaded = instantiateScene(*description, fs::path(path).parent_path().string(), scene, render, log, textures);
    if (!loaded) return Error{path + ": " + loaded.error().message};
    loaded->textures = std::move(textures);
    source.path = path;
    source.description = std::move(*description);
    return loaded;
}

} // namespace

std::vector<std::string> availableScenes() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(sceneDir(), ec))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    for (const auto& d : demoScenes())
        if (std::find(names.begin(), names.end(), d.name) == names.end()) names.emplace_back(d.name);
    std::sort(names.begin(), names.end());
    return names;
}

Result<LoadedScene> loadScene(const std::string& nameOrPath, HierarchyContext& scene, RenderContext& render,
                              ParameterRegistry& registry, Log& log, SceneSource& source, const WaterSettings* water) {
    if (endsWith(nameOrPath, ".gltf") || endsWith(nameOrPath, ".glb")) {
        auto model = instantiateModel(nameOrPath, scene, render, log);
        if (!model) return Error{"--scene: " + model.error().message};
        source = SceneSource{}; // a model is not saved back as a scene file
        return model;
    }
    if (endsWith(nameOrPath, ".json")) return loadJson(nameOrPath, scene, render, registry, log, source);
    const std::string file = sceneDir() + "/" + nameOrPath + ".json";
    std::error_code ec;
    if (nameOrPath.find('/') == std::string::npos && fs::is_regular_file(file, ec))
        return loadJson(file, scene, render, registry, log, source);
    auto built = buildDemoScene(nameOrPath, scene, render, water);
    if (!built) {
        std::string names;
        for (const auto& n : availableScenes()) names += (names.empty() ? "" : ", ") + n;
        return Error{"--scene: unknown scene '" + nameOrPath + "' (scenes: " + names + ")"};
    }
    source = SceneSource{};
    return built;
}

} // namespace penumbra
