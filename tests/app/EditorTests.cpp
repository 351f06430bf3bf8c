// SPDX-License-Identifier: MIT
// The editor driven through EditorScript, windowed under a private Xvfb and headless: the
// actions' effect on the hierarchy and on the saved file, and frames drawn with the UI without
// validation messages.
#include "app/CameraController.h"
#include "app/EditorActions.h"
#include "app/EditorUi.h"
#include "app/SceneExtraction.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "app/EditorTestSupport.h"
#include "penumbra/window/Window.h"
#include "scene/SceneFile.h"
#include "scene/SceneTestSupport.h"
#include "support/XvfbServer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace penumbra {
namespace {

// Windowed smaller (quicker under Xvfb); headless at the app's default size.
constexpr uint32_t kWindowWidth = 960, kWindowHeight = 540;
constexpr uint32_t kHeadlessWidth = 1280, kHeadlessHeight = 720;
constexpr double kDt = 1.0 / 60.0;

int indexOf(const SceneDescription& d, const std::string& name) {
    for (size_t i = 0; i < d.entities.size(); ++i)
        if (d.entities[i].name == name) return int(i);
    return -1;
}

// App's frame loop in miniature: the editor builds before extraction, its requests are carried
// out after the frame (save and screenshot through the same EditorActions as App).
class EditorSmokeTest : public ::testing::Test {
protected:
    void TearDown() override {
        if (mRender) {
            mRender->waitIdle();
            EXPECT_EQ(mRender->validationMessageCount(), 0u);
            releaseScene(mLoaded, mScene, *mRender);
        }
        // The overlay (in the RenderContext) before the ImGui context (the editor), the editor's
        // GLFW backend before the window.
        mRender.reset();
        mEditor.reset();
        mWindow.reset();
        mXvfb.reset();
        std::string messages;
        for (const LogEntry& e : mLog.entries())
            if (e.source == "validation" && e.level >= LogLevel::Warning) messages += "\n  " + e.message;
        EXPECT_TRUE(messages.empty()) << "validation messages:" << messages;
    }

    void start(bool windowed, uint32_t width = kHeadlessWidth, uint32_t height = kHeadlessHeight) {
        mLog.setEchoLevel(LogLevel::Warning);
        if (windowed) {
            auto xvfb = XvfbServer::start();
            ASSERT_TRUE(xvfb) << "the windowed editor test needs Xvfb: " << xvfb.error().message;
            mXvfb = std::move(*xvfb);
            auto window =
                Window::create({.title = "penumbra editor test", .width = kWindowWidth, .height = kWindowHeight}, mLog);
            ASSERT_TRUE(window) << window.error().message;
            mWindow = std::move(*window);
        }
        bindSettings(mRegistry, mSettings, mCameraSettings);
        mEditor = std::make_unique<EditorUi>(mLog, mRegistry, mWindow.get());
        auto render = RenderContext::create({.window = mWindow.get(),
                                             .width = width,
                                             .height = height,
                                             .validation = true,
                                             .ui = true},
                                            mLog);
        ASSERT_TRUE(render) << render.error().message;
        mRender = std::move(*render);
        auto loaded = loadScene(sceneFile("default"), mScene, *mRender, mRegistry, mLog, mSource);
        ASSERT_TRUE(loaded) << loaded.error().message;
        mLoaded = std::move(*loaded);
        mCamera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
    }

    bool frame(CaptureRequest capture = {}) {
        if (mWindow) {
            mWindow->pollEvents();
            if (mWindow->consumeResized()) mRender->notifyWindowResized();
        }
        mTime += kDt;
        aimSun(mScene, mLoaded.sun, sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
        mCamera.update(mWindow.get(), kDt, CameraController::Mode(mCameraSettings.mode), mCameraSettings.moveSpeed);
        if (Transform* ct = mScene.get<Transform>(mLoaded.camera)) mCamera.apply(*ct);
        mScene.updateTransforms(mTime, kDt);
        const RenderStats stats = mRender->stats();
        UiFrameInput in{.stats = &stats,
                        .cpuMs = 1.0,
                        .fps = 60.0,
                        .deviceName = mRender->deviceName(),
                        .scenes = availableScenes(),
                        .currentScene = mLoaded.name,
                        .scenePath = mSource.path};
        EditorScene target{mScene, *mRender, mLoaded};
        mEditor->build(float(kDt), mRender->targetWidth(), mRender->targetHeight(), in, target);
        const EditorRequests requests = mEditor->takeRequests();
        const float aspect = float(mRender->targetWidth()) / float(std::max(1u, mRender->targetHeight()));
        const SceneView view = extractSceneView(mScene, mLoaded.camera, aspect, *mRender, mTime);
        capture.display = capture.display || requests.screenshot;
        const bool drawn = mRender->renderFrame(view, mSettings, capture);
        if (requests.screenshot) {
            auto shot = mActions.writeScreenshot(mRender->capturedDisplay(), mDir.path() + "/screenshots");
            EXPECT_TRUE(shot) << shot.error().message;
            if (shot) mScreenshots.push_back(*shot);
        }
        if (!requests.saveAs.empty() || requests.save) {
            const std::string path = requests.saveAs.empty() ? mSource.path : requests.saveAs;
            auto saved = mActions.save(path, target, mSource, EditorActions::describeCamera(mCamera, false));
            EXPECT_TRUE(saved) << saved.error().message;
            if (saved) mEditor->sceneSaved();
        }
        EXPECT_TRUE(requests.open.empty() && !requests.reload) << "this harness does not switch scenes";
        return drawn;
    }

    // Runs frames until the script is done (one action per frame), plus one.
    void runScript() {
        for (int guard = 0; !mEditor->script().empty() && guard < 200; ++guard) ASSERT_TRUE(frame());
        ASSERT_TRUE(mEditor->script().empty());
        ASSERT_TRUE(frame());
    }

    Entity find(const std::string& name) {
        EditorState state;
        EditorScene target{mScene, *mRender, mLoaded};
        return EditorCommands(target, state, mLog).find(name);
    }

    glm::vec3 worldPosition(Entity e) { return glm::vec3(mScene.get<Transform>(e)->world[3]); }

    void editSaveAndCheck();

    Log mLog;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    ParameterRegistry mRegistry;
    EditorActions mActions{mLog, mRegistry};
    HierarchyContext mScene;
    LoadedScene mLoaded;
    SceneSource mSource;
    CameraController mCamera;
    double mTime = 1.0;
    TempDir mDir;
    std::vector<std::string> mScreenshots;
    std::unique_ptr<XvfbServer> mXvfb;
    std::unique_ptr<Window> mWindow;
    std::unique_ptr<EditorUi> mEditor;
    std::unique_ptr<RenderContext> mRender;
};

void EditorSmokeTest::editSaveAndCheck() {
    for (int i = 0; i < 2; ++i) ASSERT_TRUE(frame());
    const Entity smallSphere = find("Small sphere");
    ASSERT_TRUE(smallSphere);
    const glm::vec3 smallSphereWorld = worldPosition(smallSphere);
    const std::string path = mDir.path() + "/edited.json";
    EXPECT_FALSE(mEditor->dirty());

    mEditor->script()
        .select("Crate")
        .rename("Box")
        .setPosition({1.0f, 2.0f, 3.0f})
        .duplicate()
        .select("Sphere")
        .remove()
        .reparent("Small sphere", "Box")
        .reparent("Box", "Small sphere") // a cycle: refused
        .select("Slab")
        .setBaseColor({0.1f, 0.9f, 0.2f})
        .setRotation({0.0f, 45.0f, 0.0f})
        .setCastShadows(false)
        .setParameter("sun.elevation", "30")
        .create(EditorShape::Sphere)
        .rename("Ball")
        .screenshot()
        .saveAs(path);
    ASSERT_NO_FATAL_FAILURE(runScript());

    ASSERT_EQ(mEditor->script().errors().size(), 1u);
    EXPECT_NE(mEditor->script().errors()[0].find("descendants"), std::string::npos) << mEditor->script().errors()[0];
    EXPECT_FALSE(mEditor->dirty()) << "saving clears the unsaved-changes mark";
    EXPECT_EQ(mSource.path, path);

    // The live hierarchy.
    const Entity box = find("Box"), copy = find("Box copy"), slab = find("Slab"), ball = find("Ball");
    ASSERT_TRUE(box && copy && slab && ball);
    EXPECT_FALSE(find("Crate"));
    EXPECT_FALSE(find("Sphere"));
    expectNear(mScene.get<Transform>(box)->position, {1.0f, 2.0f, 3.0f}, "Box");
    expectNear(mScene.get<Transform>(copy)->position, {1.0f, 2.0f, 3.0f}, "Box copy");
    EXPECT_FALSE(mScene.parent(copy));
    EXPECT_EQ(mScene.parent(smallSphere), box);
    EXPECT_FALSE(mScene.parent(box)) << "the refused cycle changed nothing";
    expectNear(worldPosition(smallSphere), smallSphereWorld, "Small sphere keeps its place when re-parented");
    EXPECT_EQ(mScene.parent(ball), slab);
    EXPECT_EQ(mEditor->selected(), ball);
    ASSERT_TRUE(mScene.get<SceneMaterial>(slab));
    expectNear(mScene.get<SceneMaterial>(slab)->desc.baseColor, {0.1f, 0.9f, 0.2f}, "Slab colour");
    EXPECT_FALSE(mScene.get<Render>(slab)->castShadows);

    // The saved file.
    auto saved = loadSceneFile(path);
    ASSERT_TRUE(saved) << saved.error().message;
    EXPECT_FALSE(std::filesystem::exists(path + ".bak")) << "a new file has no backup";
    const int boxIndex = indexOf(*saved, "Box"), slabIndex = indexOf(*saved, "Slab");
    ASSERT_GE(boxIndex, 0);
    ASSERT_GE(slabIndex, 0);
    EXPECT_EQ(indexOf(*saved, "Sphere"), -1);
    EXPECT_EQ(indexOf(*saved, "Camera"), -1) << "the loader makes the camera";
    ASSERT_GE(indexOf(*saved, "Box copy"), 0);
    ASSERT_GE(indexOf(*saved, "Small sphere"), 0);
    ASSERT_GE(indexOf(*saved, "Ball"), 0);
    const EntityDescription& boxFile = saved->entities[size_t(boxIndex)];
    const EntityDescription& slabFile = saved->entities[size_t(slabIndex)];
    expectNear(boxFile.position, {1.0f, 2.0f, 3.0f}, "saved Box");
    EXPECT_EQ(saved->entities[size_t(indexOf(*saved, "Small sphere"))].parent, boxIndex);
    EXPECT_EQ(saved->entities[size_t(indexOf(*saved, "Ball"))].parent, slabIndex);
    EXPECT_EQ(saved->entities[size_t(indexOf(*saved, "Box copy"))].material, boxFile.material) << "copies share";
    ASSERT_TRUE(slabFile.rotationDegrees);
    expectNear(*slabFile.rotationDegrees, {0.0f, 45.0f, 0.0f}, "saved Slab rotation");
    EXPECT_FALSE(slabFile.castShadows);
    ASSERT_GE(slabFile.material, 0);
    expectNear(saved->materials[size_t(slabFile.material)].baseColor, {0.1f, 0.9f, 0.2f}, "saved Slab colour");
    bool elevation = false;
    for (const auto& [key, value] : saved->settings) elevation = elevation || (key == "sun.elevation" && value == "30");
    EXPECT_TRUE(elevation) << "changed settings are saved";

    ASSERT_EQ(mScreenshots.size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(mScreenshots[0]));
    EXPECT_NE(mScreenshots[0].find("/penumbra-"), std::string::npos);

    // Any edit marks the scene dirty again; a frame with the UI captured draws without messages.
    mEditor->script().select("Ball").setScale({2.0f, 2.0f, 2.0f});
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_TRUE(mEditor->dirty());

    // The editor's own CPU time with every window open and an entity in the inspector (budget: 2 ms).
    std::vector<double> buildMs;
    for (int i = 0; i < 30; ++i) {
        ASSERT_TRUE(frame());
        buildMs.push_back(mEditor->lastBuildMs());
    }
    std::sort(buildMs.begin(), buildMs.end());
    RecordProperty("uiBuildMedianUs", int(buildMs[buildMs.size() / 2] * 1000.0));
    std::printf("editor UI build at %ux%u: median %.3f ms, max %.3f ms\n", mRender->targetWidth(),
                mRender->targetHeight(), buildMs[buildMs.size() / 2], buildMs.back());
    ASSERT_TRUE(frame({.display = true, .includeUi = true}));
    EXPECT_EQ(mRender->capturedDisplay().width, mRender->targetWidth());
    const char* out = std::getenv("PENUMBRA_TEST_OUT");
    const std::string png =
        std::string(out && *out ? out : "/tmp") + (mWindow ? "/editor-windowed.png" : "/editor-headless.png");
    EXPECT_TRUE(writePng(png, mRender->capturedDisplay()));
    EXPECT_EQ(mRender->validationMessageCount(), 0u);
}

TEST_F(EditorSmokeTest, ScriptedEditsUnderXvfb) {
    ASSERT_NO_FATAL_FAILURE(start(true));
    editSaveAndCheck();
}

TEST_F(EditorSmokeTest, ScriptedEditsHeadless) {
    ASSERT_NO_FATAL_FAILURE(start(false));
    editSaveAndCheck();
}

// Undo and redo through the script, as Edit > Undo / Redo: every kind of edit is one step, the
// unsaved mark follows the history, a model load is undone and redone with its nodes.
TEST_F(EditorSmokeTest, UndoAndRedoHeadless) {
    ASSERT_NO_FATAL_FAILURE(start(false, 320, 200)); // small: about 40 frames are drawn
    for (int i = 0; i < 2; ++i) ASSERT_TRUE(frame());
    const Entity crate = find("Crate");
    ASSERT_TRUE(crate);
    const glm::vec3 cratePosition = mScene.get<Transform>(crate)->position;
    const size_t entities = mScene.entityCount();
    const std::string exposure = *mRegistry.get("post.exposure");
    const std::string path = mDir.path() + "/undo.json";
    const std::string box = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
    EXPECT_FALSE(mEditor->dirty());

    mEditor->script()
        .select("Crate")
        .setPosition({4.0f, 1.0f, 4.0f})
        .setParameter("post.exposure", "1.5")
        .create(EditorShape::Sphere)
        .rename("Ball")
        .addComponent(EditorComponent::Light)
        .select("Ground")
        .addModel(box);
    ASSERT_NO_FATAL_FAILURE(runScript());
    ASSERT_TRUE(mEditor->script().errors().empty()) << mEditor->script().errors().front();
    const size_t edited = mScene.entityCount();
    EXPECT_EQ(edited, entities + 1 + 1 + 2) << "a sphere, the model's entity and its two nodes";
    EXPECT_TRUE(mEditor->dirty());
    EXPECT_EQ(mEditor->history().steps(), 7u) << "the first state and six edits (selecting is none)";

    mEditor->script().undo(); // the model
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_EQ(mScene.entityCount(), entities + 1);
    EXPECT_FALSE(find("BoxTextured"));
    mEditor->script().redo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_EQ(mScene.entityCount(), edited);
    ASSERT_TRUE(find("BoxTextured"));
    EXPECT_EQ(mScene.parent(find("BoxTextured")), find("Ground"));

    // Save in the middle of the history: undoing back there clears the unsaved mark.
    mEditor->script().undo().undo().saveAs(path);
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_FALSE(mEditor->dirty());
    ASSERT_TRUE(find("Ball"));
    EXPECT_FALSE(mScene.has<Light>(find("Ball")));
    mEditor->script().undo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_TRUE(mEditor->dirty());
    EXPECT_FALSE(find("Ball"));
    mEditor->script().redo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_FALSE(mEditor->dirty()) << "back at the saved step";

    mEditor->script().undo().undo().undo().undo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_EQ(mScene.get<Transform>(crate)->position, cratePosition) << "the very entity, moved back";
    EXPECT_EQ(*mRegistry.get("post.exposure"), exposure);
    EXPECT_EQ(mScene.entityCount(), entities);
    EXPECT_TRUE(mEditor->dirty()) << "the file holds the later state";
    mEditor->script().undo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_EQ(mEditor->script().errors().size(), 1u) << "nothing left to undo";

    // A new edit drops the steps that could be redone, and the GPU resources only they needed: the
    // sphere's mesh and material, the model's mesh and material (its texture stays with the scene).
    const size_t resources = mRender->liveResourceCount();
    mEditor->script().select("Crate").setScale({1.0f, 3.0f, 1.0f}).redo();
    ASSERT_NO_FATAL_FAILURE(runScript());
    EXPECT_EQ(mEditor->script().errors().size(), 2u) << "nothing left to redo";
    EXPECT_EQ(mEditor->history().steps(), 2u);
    EXPECT_EQ(resources - mRender->liveResourceCount(), 4u);
    ASSERT_TRUE(frame({.display = true, .includeUi = true}));
    const char* out = std::getenv("PENUMBRA_TEST_OUT");
    EXPECT_TRUE(writePng(std::string(out && *out ? out : "/tmp") + "/editor-undo.png", mRender->capturedDisplay()));
    EXPECT_EQ(mRender->validationMessageCount(), 0u);
}

} // namespace
} // namespace penumbra
