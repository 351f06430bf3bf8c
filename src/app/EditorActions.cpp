// SPDX-License-Identifier: MIT
#include "app/EditorActions.h"

#include "app/SettingsBinding.h"
#include "scene/SceneCapture.h"
#include "scene/SceneFile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace penumbra {

std::vector<std::pair<std::string, std::string>> EditorActions::changedSettings() const {
    RenderSettings render;
    CameraSettings camera;
    ParameterRegistry defaults;
    bindSettings(defaults, render, camera);
    std::vector<std::pair<std::string, std::string>> out;
    for (const Param& p : mRegistry.params()) {
        const auto now = mRegistry.get(p.key), initial = defaults.get(p.key);
        // A parameter bound outside bindSettings() has no known default: it is always written.
        if (now && (!initial || *now != *initial)) out.emplace_back(p.key, *now);
    }
    return out;
}

CameraDescription EditorActions::describeCamera(const CameraController& camera, bool fly) {
    CameraDescription d{camera.focus(), camera.distance(), camera.yawDeg(), camera.pitchDeg()};
    if (fly) {
        // CameraController::forward(), which is private.
        const float yaw = glm::radians(d.yawDeg), pitch = glm::radians(d.pitchDeg);
        const glm::vec3 forward{-std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
        d.focus = camera.position() + forward * d.distance;
    }
    return d;
}

SceneDescription EditorActions::describe(const EditorScene& scene, CameraDescription camera,
                                         const std::string& saveDir) const {
    // The file accepts yaw in [-3600, 3600]; the controller's yaw grows without bound.
    camera.yawDeg = std::remainder(camera.yawDeg, 360.0f);
    camera.pitchDeg = std::clamp(camera.pitchDeg, -90.0f, 90.0f);
    return describeScene(scene.loaded, scene.hierarchy, camera, changedSettings(), saveDir);
}

Result<std::string> EditorActions::saveRecovery(const RecoveryStore& store, const EditorScene& scene,
                                                CameraDescription camera) {
    // Model paths as seen from the recovery folder, where the file is written.
    SceneDescription d = describe(scene, camera, store.directory());
    d.warnings.clear();
    auto path = store.write(scene.loaded.name, d);
    if (path) mLog.info("scene", "recovery autosave written to " + *path);
    return path;
}

Result<size_t> EditorActions::save(const std::string& path, const EditorScene& scene, SceneSource& source,
                                   CameraDescription camera) {
    std::string dir = std::filesystem::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    SceneDescription d = describe(scene, camera, dir);
    for (const std::string& w : d.warnings) mLog.warn("scene", path + ": " + w);
    const size_t lost = d.warnings.size();
    d.warnings.clear();
    if (Status s = saveSceneFileAtomic(path, d); !s) return s.error();
    source.path = path;
    source.description = std::move(d);
    mLog.info("scene", "saved " + path);
    return lost;
}

Result<std::string> EditorActions::writeScreenshot(const Image8& image, const std::string& directory) {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t seconds = system_clock::to_time_t(now);
    std::tm local{};
    localtime_r(&seconds, &local);
    char stamp[64];
    const size_t n = std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    const long millis = long(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
    std::snprintf(stamp + n, sizeof stamp - n, "-%03ld", millis);
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) return Error{"screenshot: cannot create '" + directory + "': " + ec.message()};
    const std::string path = directory + "/penumbra-" + stamp + ".png";
    if (Status s = writePng(path, image); !s) return s.error();
    mLog.info("app", "wrote " + path);
    return path;
}

} // namespace penumbra
