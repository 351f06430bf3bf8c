// SPDX-License-Identifier: MIT
// Every built-in demo scene renders headless with validation on and gives a non-trivial picture,
// with its own settings and animation as the application shows it.
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "app/SettingsBinding.h"
#include "penumbra/core/ParameterRegistry.h"
#include "support/HeadlessFixture.h"

#include <set>

namespace penumbra {
namespace {

class DemoScenes : public HeadlessRenderTest {};

TEST_F(DemoScenes, EachRendersANonTrivialPicture) {
    createRender(160, 90);
    RenderSettings defaults;
    for (const DemoSceneInfo& info : demoScenes()) {
        RenderSettings settings = defaults;
        CameraSettings cameraSettings;
        ParameterRegistry registry;
        bindSettings(registry, settings, cameraSettings);
        auto loaded = buildDemoScene(info.name, mScene, *mRender, &settings.water);
        ASSERT_TRUE(loaded.ok()) << info.name << ": " << loaded.error().message;
        for (const auto& [key, value] : loaded->settings) {
            const Status set = registry.set(key, value);
            EXPECT_TRUE(set.ok()) << info.name << ": " << key << ": " << (set.ok() ? "" : set.error().message);
        }
        if (loaded->update) loaded->update(mScene, settings, 1.5);
        CameraController camera;
        camera.setOrbit(loaded->focus, loaded->distance, loaded->yawDeg, loaded->pitchDeg);
        camera.apply(*mScene.get<Transform>(loaded->camera));
        aimSun(mScene, loaded->sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
        renderOnce(loaded->camera, settings, {.display = true}, 1.5);
        const Image8& img = mRender->capturedDisplay();
        std::set<uint32_t> colours;
        for (size_t i = 0; i < img.rgba.size(); i += 4)
            colours.insert(uint32_t(img.rgba[i]) << 16 | uint32_t(img.rgba[i + 1]) << 8 | img.rgba[i + 2]);
        EXPECT_GT(colours.size(), 200u) << info.name << " looks blank";
        const size_t before = mScene.entityCount();
        releaseScene(*loaded, mScene, *mRender);
        EXPECT_LT(mScene.entityCount(), before);
        EXPECT_EQ(mScene.entityCount(), 0u) << info.name << " left entities behind";
    }
}

} // namespace
} // namespace penumbra
