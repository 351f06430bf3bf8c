// SPDX-License-Identifier: MIT
// quality.auto end to end on lavapipe: `--bench quality --save-profile` measures a demo scene
// into a profile; the cheapest choice meeting the scene's budget must differ from the default
// settings, and an independent render with it must meet the budget against the CPU reference
// renderer (its own lit mask and HDR image, computed here, not taken from the profile).
#include "app/CameraController.h"
#include "app/QualityProfile.h"
#include "app/SceneExtraction.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "bench/BenchRunner.h"
#include "bench/SceneReference.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "reference/ImageMetrics.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace penumbra {
namespace {

constexpr uint32_t kWidth = 192, kHeight = 108;

std::string tempDir() {
    std::string dir = (std::filesystem::temp_directory_path() / "penumbra-quality-XXXXXX").string();
    return mkdtemp(dir.data()) ? dir : std::string();
}

struct Measured {
    double misclassification = 1.0, psnr = 0.0;
};

// Renders `scene` with its own settings plus `choice` and scores it against the reference.
Measured measure(const std::string& sceneName, const QualityChoice& choice, Log& log) {
    auto render = RenderContext::create({.width = kWidth, .height = kHeight, .validation = true}, log);
    EXPECT_TRUE(render.ok()) << render.error().message;
    if (!render) return {};
    HierarchyContext scene;
    RenderSettings settings;
    CameraSettings cameraSettings;
    ParameterRegistry registry;
    bindSettings(registry, settings, cameraSettings);
    SceneSource source;
    auto loaded = loadScene(sceneName, scene, **render, registry, log, source);
    EXPECT_TRUE(loaded.ok()) << loaded.error().message;
    if (!loaded) return {};
    for (const auto& [key, value] : choice.settings) EXPECT_TRUE(registry.set(key, value).ok()) << key;
    settings.ibl.enabled = false; // as the quality experiment: the reference's ambient is constant
    CameraController camera;
    camera.setOrbit(loaded->focus, loaded->distance, loaded->yawDeg, loaded->pitchDeg);
    camera.apply(*scene.get<Transform>(loaded->camera));
    aimSun(scene, loaded->sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
    scene.updateTransforms(0.0, 0.0);
    const SceneView view = extractSceneView(scene, loaded->camera, float(kWidth) / float(kHeight), **render, 0.0);
    EXPECT_TRUE((*render)->renderFrame(view, settings, {.hdr = true}));
    const ImageF hdr = (*render)->capturedHdr();
    settings.debugView = int(DebugView::ShadowFactor);
    EXPECT_TRUE((*render)->renderFrame(view, settings, {.hdr = true}));
    const ImageF factor = (*render)->capturedHdr();
    (*render)->waitIdle();
    EXPECT_EQ((*render)->validationMessageCount(), 0u);

    auto reference = referenceSceneOf(scene, view, settings);
    EXPECT_TRUE(reference.ok()) << reference.error().message;
    if (!reference) return {};
    const ReferenceRenderer tracer(*reference);
    const ImageF want = tracer.render(kWidth, kHeight);
    const ReferenceAovs aovs = tracer.renderAovs(kWidth, kHeight);
    const std::vector<uint8_t> lit = metrics::litMask(factor);
    const double peak = metrics::brightestChannel(want, aovs.hit);
    releaseScene(*loaded, scene, **render);
    return {metrics::shadowMisclassification(aovs.lit, lit, aovs.hit), metrics::psnr(hdr, want, peak, aovs.hit)};
}

class QualityAuto : public ::testing::TestWithParam<const char*> {};

TEST_P(QualityAuto, PicksCheaperSettingsThatMeetTheScenesBudget) {
    const std::string sceneName = GetParam();
    const std::string dir = tempDir();
    ASSERT_FALSE(dir.empty());
    Log log;
    log.setEchoLevel(LogLevel::Warning);
    BenchOptions options{.experiment = "quality",
                         .outDir = dir,
                         .width = kWidth,
                         .height = kHeight,
                         .quick = true,
                         .validation = true,
                         .warmupFrames = 1,
                         .measuredFrames = 3,
                         .scene = sceneName,
                         .saveProfile = true,
                         .profilePath = dir + "/quality.json"};
    ASSERT_EQ(runBench(options, log), 0);

    auto profiles = loadQualityProfiles(options.profilePath);
    ASSERT_TRUE(profiles.ok()) << profiles.error().message;
    auto render = RenderContext::create({.width = 8, .height = 8}, log);
    ASSERT_TRUE(render.ok());
    const SceneQualityProfile* profile = findQualityProfile(*profiles, (*render)->deviceName(), sceneName);
    ASSERT_NE(profile, nullptr);
    EXPECT_EQ(profile->choices.size(), 4u);

    // The budget as the app reads it: a scene file's, or a built-in scene's own.
    std::optional<QualityBudget> stated;
    const std::string path = std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/" + sceneName + ".json";
    if (std::filesystem::exists(path)) {
        auto file = loadSceneFile(path);
        ASSERT_TRUE(file.ok()) << file.error().message;
        stated = file->quality;
    } else {
        HierarchyContext built;
        auto loaded = buildDemoScene(sceneName, built, **render);
        ASSERT_TRUE(loaded.ok()) << loaded.error().message;
        stated = loaded->quality;
        releaseScene(*loaded, built, **render);
    }
    render->reset();
    ASSERT_TRUE(stated.has_value()) << "the demo scene states no budget";
    const QualityBudget budget = *stated;

    const auto choice = cheapestWithin(*profile, budget);
    ASSERT_TRUE(choice.has_value()) << "nothing measured meets the budget";
    const RenderSettings defaults;
    std::string chosen;
    bool differs = false;
    for (const auto& [key, value] : choice->settings) {
        chosen += key + "=" + value + " ";
        if (key == "shadow.resolution") differs |= value != std::to_string(defaults.shadow.resolution);
        if (key == "shadow.filter") differs |= value != "pcf3x3";
    }
    EXPECT_TRUE(differs) << "quality.auto kept the defaults: " << chosen;
    for (const QualityChoice& c : profile->choices) {
        if (meets(c, budget)) {
            EXPECT_GE(c.gpuMs, choice->gpuMs);
        }
    }

    const Measured got = measure(sceneName, *choice, log);
    EXPECT_LE(got.misclassification, budget.maxShadowMisclassification) << chosen;
    EXPECT_GE(got.psnr, budget.minPsnrDb) << chosen;
    std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(DemoScenes, QualityAuto, ::testing::Values("default", "terrain", "models"));

TEST(QualityProfileFile, RoundTripsAndRefusesNewerVersions) {
    const SceneQualityProfile p{.device = "llvmpipe",
                                .scene = "default",
                                .date = "2026-12-14",
                                .width = 64,
                                .height = 32,
                                .choices = {{.settings = {{"shadow.resolution", "512"}}, .gpuMs = 2.5,
                                             .misclassification = 0.01, .psnrDb = 41.0}}};
    auto back = parseQualityProfiles(serializeQualityProfiles({p}), "test");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->size(), 1u);
    EXPECT_EQ((*back)[0].choices[0].settings, p.choices[0].settings);
    EXPECT_EQ((*back)[0].choices[0].psnrDb, 41.0);
    auto newer = parseQualityProfiles(R"({"format": "penumbra-quality-profile", "version": 99, "profiles": []})", "f.json");
    ASSERT_FALSE(newer.ok());
    EXPECT_NE(newer.error().message.find("newer"), std::string::npos);
    auto broken = parseQualityProfiles(R"({"format": "penumbra-quality-profile", "version": 1, "profiles": [{"device": 3}]})",
                                       "f.json");
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().message.find("/profiles/0/device"), std::string::npos) << broken.error().message;
    // A budget no choice meets gives none; a bound the profile did not measure is not met.
    EXPECT_FALSE(cheapestWithin(p, {.maxShadowMisclassification = 0.001f}).has_value());
    EXPECT_TRUE(cheapestWithin(p, {.maxShadowMisclassification = 0.02f, .minPsnrDb = 40.0f}).has_value());
}

} // namespace
} // namespace penumbra
