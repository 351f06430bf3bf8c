// SPDX-License-Identifier: MIT
// Regression guard only: the golden image was made by this renderer. Correctness is checked
// against independent expectations in DefaultSceneTests.cpp.
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "app/SceneExtraction.h"
#include "support/HeadlessFixture.h"
#include "support/ImageCompare.h"

#include <cstdlib>
#include <filesystem>

namespace penumbra {
namespace {

constexpr int kTolerance = 2;              // per channel, out of 255
constexpr double kRequiredFraction = 0.999; // of pixels within the tolerance

std::string goldenDir() {
    const char* d = std::getenv("PENUMBRA_GOLDEN_DIR");
    return d && *d ? d : "tests/golden";
}

class GoldenImage : public HeadlessRenderTest {
protected:
    Image8 renderDemo(const std::string& name, ShadingModel model) {
        auto loaded = buildDemoScene(name, mScene, *mRender);
        EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
        if (!loaded.ok()) return {};
        RenderSettings settings;
        settings.material.model = int(model);
        // The seed's look is its painted sky too; the default model renders the physical one.
        if (model == ShadingModel::BlinnPhong) settings.sky.model = int(SkyModel::Gradient);
        CameraController camera;
        camera.setOrbit(loaded->focus, loaded->distance, loaded->yawDeg, loaded->pitchDeg);
        camera.apply(*mScene.get<Transform>(loaded->camera));
        aimSun(mScene, loaded->sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
        renderOnce(loaded->camera, settings, {.display = true});
        Image8 out = mRender->capturedDisplay();
        releaseScene(*loaded, mScene, *mRender);
        return out;
    }

    // Blinn-Phong's goldens are the seed's images, kept unchanged; `name` + "-pbr" the default model's.
    void check(const std::string& name, ShadingModel model) {
        const Image8 actual = renderDemo(name, model);
        ASSERT_EQ(actual.width, mWidth);
        const std::string file = model == ShadingModel::Pbr ? name + "-pbr" : name;
        const std::string golden = goldenDir() + "/" + file + ".png";
        if (const char* update = std::getenv("PENUMBRA_UPDATE_GOLDENS"); update && std::string(update) == "1") {
            ASSERT_TRUE(writePng(golden, actual).ok());
            GTEST_SKIP() << "golden updated: " << golden;
        }
        auto expected = readImage8(golden);
        ASSERT_TRUE(expected.ok()) << expected.error().message << " (run tools/update_goldens.sh)";
        const CompareResult r = compareImages(actual, *expected, kTolerance);
        if (r.sizeMismatch || r.fractionWithin < kRequiredFraction) {
            const std::string dir = outDir() + "/golden";
            std::filesystem::create_directories(dir);
            writePng(dir + "/" + file + ".actual.png", actual);
            writePng(dir + "/" + file + ".diff.png", makeDiffImage(actual, *expected, kTolerance));
            ADD_FAILURE() << file << ": " << r.fractionWithin * 100.0 << "% of pixels within " << kTolerance
                          << "/255 (max diff " << r.maxChannelDiff << "); wrote " << dir << "/" << file
                          << ".{actual,diff}.png";
        }
    }
};

TEST_F(GoldenImage, DefaultSceneBlinnPhong) {
    createRender(256, 144);
    check("default", ShadingModel::BlinnPhong);
}

TEST_F(GoldenImage, TerrainSceneBlinnPhong) {
    createRender(256, 144);
    check("terrain", ShadingModel::BlinnPhong);
}

TEST_F(GoldenImage, DefaultScenePbr) {
    createRender(256, 144);
    check("default", ShadingModel::Pbr);
}

TEST_F(GoldenImage, TerrainScenePbr) {
    createRender(256, 144);
    check("terrain", ShadingModel::Pbr);
}

} // namespace
} // namespace penumbra
