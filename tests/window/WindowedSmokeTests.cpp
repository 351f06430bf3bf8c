// SPDX-License-Identifier: MIT
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "app/EditorUi.h"
#include "app/SceneExtraction.h"
#include "app/SettingsBinding.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"
#include "penumbra/window/Window.h"
#include "support/XvfbServer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <unordered_set>
#include <utility>

namespace penumbra {
namespace {

using Clock = std::chrono::steady_clock;
constexpr uint32_t kWidth = 320;
constexpr uint32_t kHeight = 240;
constexpr double kDt = 1.0 / 60.0;
constexpr double kStartTime = 1.5;
// Generous for a loaded machine; a healthy run needs one or two frames per wait.
constexpr auto kWaitTimeout = std::chrono::seconds(10);
constexpr auto kIconifiedPhase = std::chrono::milliseconds(750);

float luminance(const uint8_t* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// Mean of blue minus red over the rows: positive for the sky, about zero for the lit ground.
float meanBlueExcess(const Image8& image, uint32_t rowBegin, uint32_t rowEnd) {
    double sum = 0.0;
    for (uint32_t y = rowBegin; y < rowEnd; ++y)
        for (uint32_t x = 0; x < image.width; ++x) sum += double(image.pixel(x, y)[2]) - double(image.pixel(x, y)[0]);
    return float(sum / (double(rowEnd - rowBegin) * image.width));
}

size_t distinctColours(const Image8& image) {
    std::unordered_set<uint32_t> colours;
    for (size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        colours.insert(uint32_t(image.rgba[i]) << 16 | uint32_t(image.rgba[i + 1]) << 8 | image.rgba[i + 2]);
    return colours.size();
}

std::string outputPath(const std::string& name) {
    const char* dir = std::getenv("PENUMBRA_TEST_OUT");
    return std::string(dir && *dir ? dir : "/tmp") + "/" + name;
}

// A private Xvfb, one window and the default scene, driven frame by frame as App::frame does
// but at a fixed clock.
class WindowedTest : public ::testing::Test {
protected:
    void SetUp() override {
        mLog.setEchoLevel(LogLevel::Warning);
        auto xvfb = XvfbServer::start();
        ASSERT_TRUE(xvfb) << "the windowed tests need Xvfb: " << xvfb.error().message;
        mXvfb = std::move(*xvfb);
        auto window = Window::create({.title = "penumbra windowed test", .width = kWidth, .height = kHeight}, mLog);
        ASSERT_TRUE(window) << window.error().message << " (DISPLAY=" << mXvfb->display() << ")";
        mWindow = std::move(*window);
    }

    void TearDown() override {
        destroyAll();
        // Also catches messages raised while the device was torn down.
        std::string messages;
        for (const LogEntry& e : mLog.entries())
            if (e.source == "validation" && e.level >= LogLevel::Warning) messages += "\n  " + e.message;
        EXPECT_TRUE(messages.empty()) << "validation messages:" << messages;
    }

    void startRender(bool ui) {
        bindSettings(mRegistry, mSettings, mCameraSettings);
        if (ui) mEditor = std::make_unique<EditorUi>(mLog, mRegistry, mWindow.get());
        auto render = RenderContext::create({.window = mWindow.get(), .validation = true, .ui = ui}, mLog);
        ASSERT_TRUE(render) << render.error().message;
        mRender = std::move(*render);
        auto loaded = buildDemoScene("default", mScene, *mRender);
        ASSERT_TRUE(loaded) << loaded.error().message;
        mLoaded = std::move(*loaded);
        mCamera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
    }

    // The ImGui context is global: the overlay (in the RenderContext) goes before the editor,
    // and the editor's GLFW backend before the window.
    void destroyAll() {
        if (mRender) {
            mRender->waitIdle();
            releaseScene(mLoaded, mScene, *mRender);
        }
        mRender.reset();
        mEditor.reset();
        mWindow.reset();
        mXvfb.reset();
    }

    // One frame; unlike App it also calls renderFrame while minimised, to exercise that path.
    // `advanceClock` false renders the same scene time again. Returns whether it drew.
    bool frame(const CaptureRequest& capture = {}, bool advanceClock = true) {
        mWindow->pollEvents();
        if (mWindow->consumeResized()) mRender->notifyWindowResized();
        if (advanceClock) mTime += kDt;
        aimSun(mScene, mLoaded.sun, sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
        mCamera.update(mWindow.get(), kDt, CameraController::Mode(mCameraSettings.mode), mCameraSettings.moveSpeed);
        if (Transform* ct = mScene.get<Transform>(mLoaded.camera)) mCamera.apply(*ct);
        if (Camera* cam = mScene.get<Camera>(mLoaded.camera))
            cam->verticalFovRad = glm::radians(mCameraSettings.verticalFovDeg);
        mScene.updateTransforms(mTime, kDt);
        const float aspect = float(mRender->targetWidth()) / float(std::max(1u, mRender->targetHeight()));
        const SceneView view = extractSceneView(mScene, mLoaded.camera, aspect, *mRender, mTime);
        if (mEditor) {
            const RenderStats stats = mRender->stats();
            UiFrameInput in{.stats = &stats,
                            .cpuMs = 1.0,
                            .fps = 60.0,
                            .deviceName = mRender->deviceName(),
                            .currentScene = mLoaded.name};
            for (const auto& s : demoScenes()) in.scenes.emplace_back(s.name);
            EditorScene target{mScene, *mRender, mLoaded};
            mEditor->build(float(kDt), mRender->targetWidth(), mRender->targetHeight(), in, target);
        }
        return mRender->renderFrame(view, mSettings, capture);
    }

    // Renders until a drawn frame leaves done() true; false after kWaitTimeout.
    bool renderUntil(const std::function<bool()>& done) {
        const auto deadline = Clock::now() + kWaitTimeout;
        while (Clock::now() < deadline)
            if (frame() && done()) return true;
        return false;
    }

    bool targetIs(uint32_t width, uint32_t height) const {
        return mRender->targetWidth() == width && mRender->targetHeight() == height;
    }

    void resizeAndRender(uint32_t width, uint32_t height) {
        mWindow->setSize(width, height);
        EXPECT_TRUE(renderUntil([&] { return targetIs(width, height); }))
            << "the swapchain is " << mRender->targetWidth() << "x" << mRender->targetHeight() << ", window asked for "
            << width << "x" << height << ", framebuffer " << mWindow->framebufferWidth() << "x"
            << mWindow->framebufferHeight();
        for (int i = 0; i < 3; ++i)
            EXPECT_TRUE(frame()) << "frame " << i << " after the resize to " << width << "x" << height;
        EXPECT_TRUE(targetIs(width, height));
    }

    Log mLog;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    ParameterRegistry mRegistry;
    HierarchyContext mScene;
    LoadedScene mLoaded;
    CameraController mCamera;
    double mTime = kStartTime;
    std::unique_ptr<XvfbServer> mXvfb;
    std::unique_ptr<Window> mWindow;
    std::unique_ptr<EditorUi> mEditor;
    std::unique_ptr<RenderContext> mRender;
};

TEST_F(WindowedTest, RendersResizesIconifiesAndCapturesWithoutValidationMessages) {
    ASSERT_NO_FATAL_FAILURE(startRender(false));
    EXPECT_TRUE(targetIs(kWidth, kHeight));
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(frame()) << "frame " << i;

    resizeAndRender(400, 300);
    resizeAndRender(256, 200);

    // Without a window manager (bare Xvfb) iconifying may change nothing; either way frames must
    // keep returning promptly and drawing must resume after restore().
    mWindow->iconify();
    const auto iconifiedUntil = Clock::now() + kIconifiedPhase;
    int attempts = 0, skipped = 0;
    while (Clock::now() < iconifiedUntil && attempts < 200) {
        ++attempts;
        if (!frame()) {
            ++skipped;
            mWindow->waitEvents();
        }
    }
    RecordProperty("framesSkippedWhileIconified", skipped);
    mWindow->restore();
    EXPECT_TRUE(renderUntil([] { return true; })) << "no frame drawn within 10 s of restore()";
    EXPECT_TRUE(renderUntil([&] { return targetIs(256, 200); }));

    ASSERT_TRUE(frame({.display = true}));
    const Image8& shot = mRender->capturedDisplay();
    ASSERT_EQ(shot.width, 256u);
    ASSERT_EQ(shot.height, 200u);
    ASSERT_EQ(shot.rgba.size(), size_t(256) * 200 * 4);
    EXPECT_TRUE(writePng(outputPath("windowed-smoke.png"), shot));
    EXPECT_GE(distinctColours(shot), 100u) << "see " << outputPath("windowed-smoke.png");
    // The camera looks down on the ground plane: in the top rows the painted sky beyond the plane
    // (bluish even below the horizon; the physical sky shows the planet's ground there), the plane
    // in the bottom ones.
    mSettings.sky.model = int(SkyModel::Gradient);
    ASSERT_TRUE(frame({.display = true}));
    const float sky = meanBlueExcess(shot, 0, shot.height / 10);
    const float ground = meanBlueExcess(shot, shot.height * 9 / 10, shot.height);
    EXPECT_GT(sky, ground + 10.0f) << "sky " << sky << ", ground " << ground << "; see "
                                   << outputPath("windowed-smoke.png");

    EXPECT_EQ(mRender->validationMessageCount(), 0u);
    destroyAll();
}

// A resize storm: 40 sizes in quick succession, most without a frame between them, some tiny,
// then the window settles and frames must draw at its final size with no validation message.
TEST_F(WindowedTest, ResizeStormSettlesWithoutValidationMessages) {
    ASSERT_NO_FATAL_FAILURE(startRender(false));
    ASSERT_TRUE(frame());
    uint32_t seed = 12345;
    auto next = [&seed](uint32_t lo, uint32_t hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (seed >> 8) % (hi - lo + 1);
    };
    for (int i = 0; i < 40; ++i) {
        mWindow->setSize(next(1, 480), next(1, 360));
        if (i % 3 == 0) (void)frame(); // may skip while the swapchain is out of date
    }
    resizeAndRender(320, 180);
    EXPECT_EQ(mRender->validationMessageCount(), 0u);
    destroyAll();
}

TEST_F(WindowedTest, EditorUiRendersWindowedWithoutValidationMessages) {
    ASSERT_NO_FATAL_FAILURE(startRender(true));
    ASSERT_TRUE(mEditor->visible());
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(frame()) << "frame " << i;

    // The same scene frame read back before and after the overlay: the Stats window at (10, 10)
    // must have drawn over it.
    ASSERT_TRUE(frame({.display = true, .includeUi = false}));
    const Image8 bare = mRender->capturedDisplay();
    ASSERT_TRUE(frame({.display = true, .includeUi = true}, false));
    const Image8 withUi = mRender->capturedDisplay();
    ASSERT_EQ(bare.width, withUi.width);
    ASSERT_EQ(bare.height, withUi.height);
    uint32_t changed = 0, total = 0;
    for (uint32_t y = 12; y < std::min(60u, bare.height); ++y)
        for (uint32_t x = 12; x < std::min(300u, bare.width); ++x, ++total)
            if (std::abs(luminance(bare.pixel(x, y)) - luminance(withUi.pixel(x, y))) > 8.0f) ++changed;
    EXPECT_GT(changed, total / 4) << "the overlay changed " << changed << " of " << total << " pixels";

    resizeAndRender(288, 216);
    EXPECT_EQ(mRender->validationMessageCount(), 0u);
    destroyAll();
}

} // namespace
} // namespace penumbra
