// SPDX-License-Identifier: MIT
#include "bench/BenchScene.h"

#include "app/CameraController.h"
#include "app/SceneLoader.h"
#include "penumbra/hierarchy/Components.h"

namespace penumbra {

Result<BenchScene> loadBenchScene(BenchContext& c) { return loadBenchScene(c, c.options().scene); }

Result<BenchScene> loadBenchScene(BenchContext& c, const std::string& scene) {
    SceneSource source;
    auto loaded = loadScene(scene, c.scene(), c.render(), c.registry(), c.log(), source);
    if (!loaded) return loaded.error();
    BenchScene out;
    out.loaded = std::move(*loaded);
    out.settings = source.description ? source.description->settings : out.loaded.settings;
    CameraController camera;
    camera.setOrbit(out.loaded.focus, out.loaded.distance, out.loaded.yawDeg, out.loaded.pitchDeg);
    if (Transform* t = c.scene().get<Transform>(out.loaded.camera)) camera.apply(*t);
    return out;
}

void applySceneSettings(BenchContext& c, const BenchScene& scene) {
    for (const auto& [key, value] : scene.settings)
        if (c.caseValue(key).empty()) (void)c.set(key, value);
    const SunSettings& sun = c.settings().sun;
    aimSun(c.scene(), scene.loaded.sun, sunDirection(sun), sun.color, sun.intensity);
}

} // namespace penumbra
