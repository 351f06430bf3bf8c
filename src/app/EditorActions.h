// SPDX-License-Identifier: MIT
#pragma once
#include "app/CameraController.h"
#include "app/EditorState.h"
#include "app/RecoveryStore.h"
#include "app/SceneLoader.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// The parts of the editor's requests that need no App internals, shared by App and the tests.
class EditorActions {
public:
    EditorActions(Log& log, const ParameterRegistry& registry) : mLog(log), mRegistry(registry) {}

    // Writes the live scene (describeScene) with every setting that differs from its default and
    // `camera` to `path` through saveSceneFileAtomic (a newer-version file there is refused), then
    // makes `path` the scene's file in `source`. Returns how many entities lost something that the
    // format cannot hold; each is logged as a warning.
    Result<size_t> save(const std::string& path, const EditorScene& scene, SceneSource& source,
                        CameraDescription camera);
    // Writes the live scene as save() does, but to `store`'s recovery file; `source` is untouched.
    Result<std::string> saveRecovery(const RecoveryStore& store, const EditorScene& scene, CameraDescription camera);
    // The view to save: the orbit, or in fly mode an orbit around the point ahead of the camera.
    static CameraDescription describeCamera(const CameraController& camera, bool fly);
    // Writes `image` to "<directory>/penumbra-<local time yyyymmdd-hhmmss-mmm>.png", creating the
    // directory; returns the path.
    Result<std::string> writeScreenshot(const Image8& image, const std::string& directory = "screenshots");
    // Parameters whose value differs from bindSettings()' defaults, in registration order.
    std::vector<std::pair<std::string, std::string>> changedSettings() const;

private:
    // `saveDir`: the folder the file goes to, for model paths (describeScene).
    SceneDescription describe(const EditorScene& scene, CameraDescription camera, const std::string& saveDir = {}) const;

    Log& mLog;
    const ParameterRegistry& mRegistry;
};

} // namespace penumbra
