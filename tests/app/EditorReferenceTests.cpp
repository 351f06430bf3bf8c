// SPDX-License-Identifier: MIT
// The editor's Reference window (ReferencePreview, ReferenceTrace): the trace runs beside the
// frames, its progressive batches agree with one render of the same samples, and the viewport
// shows exactly the reference (through the engine's own exposure and tone mapping) or the error
// map when asked. The reference's accuracy itself is tests/reference/PathTracerTests.cpp's.
#include "app/CameraController.h"
#include "app/EditorTestSupport.h"
#include "app/EditorUi.h"
#include "app/ReferencePreview.h"
#include "app/SceneExtraction.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "penumbra/window/Window.h"
#include "support/XvfbServer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <thread>

namespace penumbra {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 96;
constexpr double kDt = 1.0 / 60.0;

std::string outDir() {
    const char* out = std::getenv("PENUMBRA_TEST_OUT");
    return out && *out ? out : "/tmp";
}

class ReferenceWindowTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_NO_FATAL_FAILURE(start(false)); }

    // Windowed: a GLFW window on a private Xvfb, the editor's GLFW backend; else headless.
    void start(bool windowed) {
        mLog.setEchoLevel(LogLevel::Warning);
        if (windowed) {
            auto xvfb = XvfbServer::start();
            ASSERT_TRUE(xvfb) << "the windowed test needs Xvfb: " << xvfb.error().message;
            mXvfb = std::move(*xvfb);
            auto window = Window::create({.title = "penumbra reference test", .width = 480, .height = 270}, mLog);
            ASSERT_TRUE(window) << window.error().message;
            mWindow = std::move(*window);
        }
        bindSettings(mRegistry, mSettings, mCameraSettings);
        mEditor = std::make_unique<EditorUi>(mLog, mRegistry, mWindow.get());
        auto render = RenderContext::create(
            {.window = mWindow.get(), .width = kWidth, .height = kHeight, .validation = true, .ui = true}, mLog);
        ASSERT_TRUE(render) << render.error().message;
        mRender = std::move(*render);
        SceneSource source;
        auto loaded = loadScene(sceneFile("default"), mScene, *mRender, mRegistry, mLog, source);
        ASSERT_TRUE(loaded) << loaded.error().message;
        mLoaded = std::move(*loaded);
        mCamera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
    }
    void TearDown() override { stop(); }

    void stop() {
        if (mRender) {
            mPreview.reset(*mRender);
            mRender->waitIdle();
            EXPECT_EQ(mRender->validationMessageCount(), 0u);
            releaseScene(mLoaded, mScene, *mRender);
        }
        // The overlay (in the RenderContext) before the ImGui context, the editor before the window.
        mRender.reset();
        mEditor.reset();
        mWindow.reset();
        mXvfb.reset();
    }

    // App::frame in miniature, with the preview around renderFrame as App has it.
    void frame(CaptureRequest capture = {}) {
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
        const ReferenceStatus status = mPreview.status();
        UiFrameInput in{.stats = &stats, .deviceName = mRender->deviceName(), .currentScene = mLoaded.name,
                        .reference = &status};
        EditorScene target{mScene, *mRender, mLoaded};
        const uint32_t width = mRender->targetWidth(), height = mRender->targetHeight();
        mEditor->build(float(kDt), width, height, in, target);
        const EditorRequests requests = mEditor->takeRequests();
        const SceneView view = extractSceneView(mScene, mLoaded.camera, float(width) / float(height), *mRender, mTime);
        const RenderSettings drawWith = mPreview.beforeFrame(requests.reference, *mRender, mSettings, capture);
        ASSERT_TRUE(mRender->renderFrame(view, drawWith, capture));
        mPreview.afterFrame(*mRender, mScene, view, mSettings);
    }

    // Frames until the trace is done; the guard only stops a hang.
    void waitForTrace() {
        const auto start = std::chrono::steady_clock::now();
        while (mPreview.status().progress.running) {
            ASSERT_NO_FATAL_FAILURE(frame());
            ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::minutes(3)) << "the trace does not end";
        }
    }

    Log mLog;
    std::unique_ptr<XvfbServer> mXvfb;
    std::unique_ptr<Window> mWindow;
    ParameterRegistry mRegistry;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    HierarchyContext mScene;
    std::unique_ptr<EditorUi> mEditor;
    std::unique_ptr<RenderContext> mRender;
    LoadedScene mLoaded;
    CameraController mCamera;
    ReferencePreview mPreview;
    double mTime = 0.0;
};

TEST_F(ReferenceWindowTest, TracesBesideTheFramesAndShowsTheReferenceAndTheErrorMap) {
    // Without the sky the truth lights with the constant ambient, as the engine does without IBL
    // (the sky-lit truth's table is docs/path-tracer.md's, seconds to build).
    ASSERT_TRUE(mRegistry.set("ibl.enabled", "false"));
    ASSERT_TRUE(mRegistry.set("sky.enabled", "false"));
    ASSERT_NO_FATAL_FAILURE(frame());
    mEditor->script().traceReference(8);
    ASSERT_NO_FATAL_FAILURE(frame());
    // The frame that started the trace returned before any sample was done: it runs beside them.
    ReferenceStatus status = mPreview.status();
    EXPECT_TRUE(status.traced);
    EXPECT_EQ(status.progress.target, 8u);
    EXPECT_LT(status.progress.samples, 8u);
    ASSERT_NO_FATAL_FAILURE(waitForTrace());
    status = mPreview.status();
    EXPECT_EQ(status.progress.samples, 8u);
    EXPECT_TRUE(status.progress.error.empty()) << status.progress.error;
    EXPECT_GT(status.progress.noiseRms, 0.0);
    EXPECT_FALSE(status.stale);

    // Reference: the HDR target holds the trace's mean (to half precision) before post processing.
    mEditor->script().showReference(ReferenceDisplay::Reference);
    ASSERT_NO_FATAL_FAILURE(frame({.hdr = true}));
    const PathTracedImage truth = mPreview.reference();
    const ImageF& shown = mRender->capturedHdr();
    ASSERT_EQ(shown.rgba.size(), truth.mean.rgba.size());
    size_t off = 0;
    for (size_t i = 0; i < shown.rgba.size(); ++i)
        if (i % 4 != 3 && std::abs(shown.rgba[i] - truth.mean.rgba[i]) > 1e-3f * std::max(1.0f, truth.mean.rgba[i])) off++;
    EXPECT_EQ(off, 0u);
    ASSERT_NO_FATAL_FAILURE(frame({.display = true, .includeUi = true}));
    EXPECT_TRUE(writePng(outDir() + "/reference-window.png", mRender->capturedDisplay()));

    // Error: the display shows the heat map's colours, exposure and tone mapping bypassed.
    mEditor->script().showReference(ReferenceDisplay::Error);
    ASSERT_NO_FATAL_FAILURE(frame({.display = true}));
    const Image8 map = mPreview.errorMap();
    const Image8& display = mRender->capturedDisplay();
    ASSERT_EQ(display.rgba.size(), map.rgba.size());
    int worst = 0;
    size_t grey = 0;
    for (size_t i = 0; i < map.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        worst = std::max(worst, std::abs(int(display.rgba[i]) - int(map.rgba[i])));
        grey += map.rgba[i] == 96 ? 1 : 0;
    }
    EXPECT_LE(worst, 1);
    EXPECT_TRUE(writePng(outDir() + "/reference-window-error.png", display));
    EXPECT_GT(grey, 0u) << "the sky is left out of the error map";
    EXPECT_LT(grey, map.rgba.size() * 3 / 4) << "the map shows surfaces";

    // Engine: the scene's own image again.
    mEditor->script().showReference(ReferenceDisplay::Engine);
    ASSERT_NO_FATAL_FAILURE(frame({.hdr = true}));
    const ImageF& engine = mRender->capturedHdr();
    ASSERT_EQ(engine.rgba.size(), mPreview.engineImage().rgba.size());
    double diff = 0.0;
    for (size_t i = 0; i < engine.rgba.size(); ++i) diff = std::max(diff, double(std::abs(engine.rgba[i] - mPreview.engineImage().rgba[i])));
    EXPECT_LT(diff, 1e-3);

    // Moving the camera makes the trace stale; a scene switch forgets it.
    mCamera.setOrbit(mLoaded.focus, mLoaded.distance * 1.5f, mLoaded.yawDeg + 20.0f, mLoaded.pitchDeg);
    ASSERT_NO_FATAL_FAILURE(frame());
    EXPECT_TRUE(mPreview.status().stale);
    mPreview.reset(*mRender);
    EXPECT_FALSE(mPreview.status().traced);
    EXPECT_EQ(mPreview.display(), ReferenceDisplay::Engine);
}

// In a real window (GLFW on Xvfb, presented): the same flow end to end, and a screenshot with the
// window open to look at.
TEST_F(ReferenceWindowTest, TracesAndShowsTheReferenceInAWindowUnderXvfb) {
    stop();
    ASSERT_NO_FATAL_FAILURE(start(true));
    ASSERT_TRUE(mRegistry.set("ibl.enabled", "false"));
    ASSERT_TRUE(mRegistry.set("sky.enabled", "false"));
    ASSERT_NO_FATAL_FAILURE(frame());
    mEditor->script().traceReference(4);
    ASSERT_NO_FATAL_FAILURE(frame());
    ASSERT_NO_FATAL_FAILURE(waitForTrace());
    EXPECT_EQ(mPreview.status().progress.samples, 4u);
    EXPECT_EQ(mPreview.reference().mean.width, mRender->targetWidth());
    mEditor->script().showReference(ReferenceDisplay::Reference);
    ASSERT_NO_FATAL_FAILURE(frame({.hdr = true}));
    const PathTracedImage truth = mPreview.reference();
    const ImageF& shown = mRender->capturedHdr();
    ASSERT_EQ(shown.rgba.size(), truth.mean.rgba.size());
    double worst = 0.0;
    for (size_t i = 0; i < shown.rgba.size(); ++i)
        if (i % 4 != 3) worst = std::max(worst, double(std::abs(shown.rgba[i] - truth.mean.rgba[i])) / std::max(1.0f, truth.mean.rgba[i]));
    EXPECT_LT(worst, 1e-3);
    ASSERT_NO_FATAL_FAILURE(frame({.display = true, .includeUi = true}));
    EXPECT_TRUE(writePng(outDir() + "/reference-window-xvfb.png", mRender->capturedDisplay()));
}

TEST_F(ReferenceWindowTest, CancelStopsTheTraceAndKeepsWhatItHas) {
    mEditor->script().traceReference(4096);
    ASSERT_NO_FATAL_FAILURE(frame());
    ASSERT_NO_FATAL_FAILURE(frame());
    ReferenceRequest cancel{.cancel = true};
    CaptureRequest none;
    mPreview.beforeFrame(cancel, *mRender, mSettings, none); // joins the thread after its batch
    const ReferenceStatus status = mPreview.status();
    EXPECT_FALSE(status.progress.running);
    EXPECT_LT(status.progress.samples, 4096u);
    EXPECT_EQ(mPreview.reference().mean.rgba.empty(), status.progress.samples == 0);
}

} // namespace

// The progressive sum is the estimator of one render with as many samples: batches with seeds of
// their own agree with a single 32-sample render within the two images' noise.
TEST(ReferenceTrace, BatchesAgreeWithOneRenderOfAsManySamples) {
    uint32_t done = 0, batches = 0;
    for (uint32_t n; (n = ReferenceTrace::batchSamples(batches, done, 30)) > 0; ++batches) done += n;
    EXPECT_EQ(done, 30u);
    EXPECT_EQ(ReferenceTrace::batchSamples(0, 0, 30), 2u);

    ReferenceScene scene;
    scene.spheres.push_back({.centre = {0.0f, 1.0f, 0.0f}, .radius = 1.0f, .material = {.albedo = glm::vec3(0.7f)}});
    scene.planes.push_back({.height = 0.0f, .material = {.albedo = glm::vec3(0.5f)}});
    scene.sun = {.toSun = glm::normalize(glm::vec3(0.4f, 1.0f, 0.3f)), .intensity = 2.0f, .angularDiameterDeg = 2.0f};
    scene.ambient = glm::vec3(0.3f);
    scene.view = glm::lookAt(glm::vec3(0.0f, 2.0f, 6.0f), glm::vec3(0.0f, 0.8f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    scene.proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
    scene.proj[1][1] *= -1.0f;
    const PathTracerOptions options{.width = 48, .height = 48, .threads = 2};
    ReferenceTrace trace;
    trace.start(scene, options, 32);
    trace.cancel(); // waits; a cancel this early may stop it, so trace again and let it finish
    trace.start(scene, options, 32);
    while (trace.progress().running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(trace.progress().samples, 32u);
    const PathTracedImage batched = trace.image();

    auto tracer = PathTracer::create(scene);
    ASSERT_TRUE(tracer) << tracer.error().message;
    PathTracerOptions once = options;
    once.samplesPerPixel = 32;
    once.seed = 0xC0FFEEull; // not batch 0's seed, so the two estimates are independent
    const PathTracedImage single = (*tracer)->render(once);
    double z2 = 0.0, seBatched = 0.0, seSingle = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < single.mean.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        const double a = batched.standardError.rgba[i], b = single.standardError.rgba[i];
        seBatched += a * a;
        seSingle += b * b;
        if (a + b <= 0.0) continue;
        const double d = batched.mean.rgba[i] - single.mean.rgba[i];
        z2 += d * d / (a * a + b * b);
        n++;
    }
    ASSERT_GT(n, 1000u);
    // Independent unbiased estimates: the squared difference over its variance averages to 1.
    RecordProperty("meanZ2", std::to_string(z2 / double(n)));
    EXPECT_NEAR(z2 / double(n), 1.0, 0.25);
    // Both estimate the same per-pixel noise.
    EXPECT_NEAR(std::sqrt(seBatched / seSingle), 1.0, 0.15);
    EXPECT_NE(batched.mean.rgba, single.mean.rgba) << "the batches use seeds of their own";
}

} // namespace penumbra
