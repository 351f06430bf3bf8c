// SPDX-License-Identifier: MIT
// describeScene(): a scene file through the live hierarchy and back, with and without edits made
// through EditorCommands (headless lavapipe, validation on).
#include "app/EditorActions.h"
#include "app/EditorCommands.h"
#include "app/EditorTestSupport.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "penumbra/render/RenderContext.h"
#include "scene/SceneCapture.h"
#include "scene/SceneFile.h"
#include "scene/SceneTestSupport.h"
#include "support/HeadlessFixture.h"

#include <algorithm>

namespace penumbra {
namespace {

class SceneRoundTrip : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        bindSettings(mRegistry, mSettings, mCameraSettings);
        createRender(96, 64);
    }
    void TearDown() override {
        if (mRender) releaseScene(mLoaded, mScene, *mRender);
        HeadlessRenderTest::TearDown();
    }

    void load(const std::string& path) {
        if (mRender) releaseScene(mLoaded, mScene, *mRender);
        auto loaded = loadScene(path, mScene, *mRender, mRegistry, mLog, mSource);
        ASSERT_TRUE(loaded) << loaded.error().message;
        mLoaded = std::move(*loaded);
    }

    void renderScene() {
        mScene.updateTransforms(0.0, 1.0 / 60.0);
        renderOnce(mLoaded.camera, mSettings, {});
    }

    ParameterRegistry mRegistry;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    LoadedScene mLoaded;
    SceneSource mSource;
    TempDir mDir;
};

TEST_F(SceneRoundTrip, DefaultSceneThroughTheLiveHierarchy) {
    ASSERT_NO_FATAL_FAILURE(load(sceneFile("default")));
    ASSERT_TRUE(mSource.description);
    const SceneDescription original = *mSource.description;
    const SceneDescription live = describeScene(mLoaded, mScene, original.camera, original.settings);
    EXPECT_TRUE(live.warnings.empty()) << live.warnings.front();
    EXPECT_EQ(live.name, original.name);
    EXPECT_EQ(live.materials, original.materials);
    ASSERT_EQ(live.entities.size(), original.entities.size());
    for (size_t i = 0; i < live.entities.size(); ++i) {
        const EntityDescription &a = live.entities[i], &b = original.entities[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.parent, b.parent) << a.name;
        EXPECT_EQ(a.position, b.position) << a.name;
        EXPECT_EQ(a.rotationDegrees, b.rotationDegrees) << a.name << ": degrees are kept as written";
        expectSameRotation(entityRotation(a), entityRotation(b), a.name);
        EXPECT_EQ(a.scale, b.scale) << a.name;
        EXPECT_EQ(a.primitive, b.primitive) << a.name;
        EXPECT_EQ(a.material, b.material) << a.name;
        EXPECT_EQ(a.castShadows, b.castShadows) << a.name;
    }
    // Unedited, the live scene writes the very text the original description does.
    EXPECT_EQ(serializeScene(live), serializeScene(original));

    const std::vector<EntityState> before = liveEntities(mLoaded, mScene);
    const std::string path = mDir.path() + "/default-copy.json";
    ASSERT_TRUE(saveSceneFileAtomic(path, live).ok());
    ASSERT_NO_FATAL_FAILURE(load(path));
    expectSameEntities(before, liveEntities(mLoaded, mScene));
    renderScene();
}

TEST_F(SceneRoundTrip, EditsSurviveSaveAndLoad) {
    ASSERT_NO_FATAL_FAILURE(load(sceneFile("default")));
    mScene.updateTransforms(0.0, 1.0 / 60.0);
    EditorState state;
    EditorScene target{mScene, *mRender, mLoaded};
    EditorCommands c(target, state, mLog);

    const Entity crate = c.find("Crate"), lid = c.find("Crate lid"), sphere = c.find("Sphere");
    ASSERT_TRUE(crate && lid && sphere);
    EXPECT_TRUE(c.rename(crate, "Box"));
    EXPECT_TRUE(c.setPosition(crate, {2.0f, 1.0f, -1.0f}));
    mScene.updateTransforms(0.0, 1.0 / 60.0);
    const glm::mat4 lidWorld = mScene.get<Transform>(lid)->world;
    EXPECT_TRUE(c.reparent(lid, crate));
    EXPECT_FALSE(c.reparent(crate, lid)) << "a cycle";
    mScene.updateTransforms(0.0, 1.0 / 60.0);
    for (int col = 0; col < 4; ++col)
        expectNear(glm::vec3(mScene.get<Transform>(lid)->world[col]), glm::vec3(lidWorld[col]), "lid world");

    const size_t materials = mLoaded.materials.size();
    const MaterialHandle oldBlue = mScene.get<Render>(sphere)->material;
    const size_t oldIndex =
        size_t(std::find(mLoaded.materials.begin(), mLoaded.materials.end(), oldBlue) - mLoaded.materials.begin());
    MaterialDescription blue = mScene.get<SceneMaterial>(sphere)->desc;
    blue.baseColor = {0.1f, 0.9f, 0.2f};
    blue.shininess = 7.0f;
    ASSERT_TRUE(c.setMaterial(sphere, blue).ok());
    EXPECT_NE(mScene.get<Render>(sphere)->material, oldBlue) << "a new GPU material";
    EXPECT_EQ(mLoaded.materials.size(), materials + 1) << "the old one stays for undo until the scene goes";
    EXPECT_EQ(mLoaded.materials[oldIndex], mScene.get<Render>(sphere)->material)
        << "the new material takes the old one's place";
    EXPECT_EQ(mLoaded.materials.back(), oldBlue);

    const Entity pillar = c.find("Pillar");
    auto copy = c.duplicate(pillar);
    ASSERT_TRUE(copy);
    EXPECT_EQ(mScene.name(*copy), "Pillar copy");
    EXPECT_EQ(mScene.get<Render>(*copy)->material, mScene.get<Render>(pillar)->material);
    EXPECT_TRUE(c.setRotationDegrees(*copy, {0.0f, 45.0f, 0.0f}));
    EXPECT_EQ(c.materialUsers(pillar), 4u) << "ivory: Crate lid, Pillar, Slab and the copy";
    ASSERT_TRUE(c.separateMaterial(*copy).ok());
    EXPECT_EQ(c.materialUsers(pillar), 3u);

    EXPECT_TRUE(c.destroy(c.find("Small sphere")));
    EXPECT_FALSE(c.destroy(mLoaded.camera)) << "the loader's camera stays";
    auto ball = c.create(EditorShape::Sphere, crate);
    ASSERT_TRUE(ball);
    EXPECT_TRUE(c.rename(*ball, "Ball"));
    PrimitiveDescription big{.kind = PrimitiveKind::Sphere, .radius = 2.0f, .segments = 12, .rings = 6};
    ASSERT_TRUE(c.setPrimitive(*ball, big).ok());
    ASSERT_TRUE(c.addComponent(c.find("Ground"), EditorComponent::Light).ok());
    EXPECT_TRUE(c.removeComponent(c.find("Ground"), EditorComponent::Light));
    EXPECT_TRUE(state.dirty);
    renderScene();

    const std::vector<EntityState> before = liveEntities(mLoaded, mScene);
    const std::string path = mDir.path() + "/edited.json";
    EditorActions actions(mLog, mRegistry);
    ASSERT_TRUE(actions.save(path, target, mSource, CameraDescription{}).ok());
    EXPECT_EQ(mSource.path, path);
    ASSERT_NO_FATAL_FAILURE(load(path));
    expectSameEntities(before, liveEntities(mLoaded, mScene));
    auto saved = loadSceneFile(path);
    ASSERT_TRUE(saved);
    // ground, red, the new blue, ivory, the copy's ivory, Ball's; gold went with Small sphere.
    EXPECT_EQ(saved->materials.size(), 6u);
    renderScene();
}

TEST_F(SceneRoundTrip, BuiltInScenesSaveWhatTheyCanAndSayWhatNot) {
    ASSERT_NO_FATAL_FAILURE(load("water"));
    if (mSource.description) GTEST_SKIP() << "water is a scene file now";
    const SceneDescription d = describeScene(mLoaded, mScene, CameraDescription{}, {});
    EXPECT_EQ(d.entities.size(), mLoaded.entities.size() - 2) << "all but the camera and the sun";
    EXPECT_FALSE(d.warnings.empty()) << "the meshes of a C++ scene are made in code";
    const std::string path = mDir.path() + "/water.json";
    EditorActions actions(mLog, mRegistry);
    ASSERT_TRUE(actions.save(path, EditorScene{mScene, *mRender, mLoaded}, mSource, CameraDescription{}).ok());
    ASSERT_NO_FATAL_FAILURE(load(path));
    EXPECT_EQ(mLoaded.entities.size(), d.entities.size() + 2);
}

} // namespace
} // namespace penumbra
