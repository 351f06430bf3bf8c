// SPDX-License-Identifier: MIT
#include "app/App.h"

#include "app/QualityProfile.h"
#include "app/SceneExtraction.h"
#include "app/ShutdownSignal.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstdio>

namespace penumbra {
namespace {

constexpr double kFixedDt = 1.0 / 60.0;
constexpr uint32_t kDefaultHeadlessFrames = 30;

double nowSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

App::App(CommandLineOptions options) : mOptions(std::move(options)) { mStartSeconds = nowSeconds(); }

App::~App() {
    if (mRender) {
        mRender->waitIdle();
        releaseScene(mLoaded, mScene, *mRender);
    }
}

double App::simulationTime(uint64_t frameIndex) const {
    if (mOptions.time) return *mOptions.time + double(frameIndex) * kFixedDt;
    return nowSeconds() - mStartSeconds;
}

int App::init() {
    installShutdownSignalHandlers();
    bindSettings(mRegistry, mSettings, mCameraSettings);
    // Check --set before opening anything; they are applied again after the scene's own settings.
    for (const auto& [key, value] : mOptions.sets) {
        if (Status s = mRegistry.set(key, value); !s) {
            std::fprintf(stderr, "penumbra: --set %s=%s: %s\n", key.c_str(), value.c_str(), s.error().message.c_str());
            return kExitUsage;
        }
    }
    mHeadless = mOptions.headless || !Window::displayAvailable();
    if (!mHeadless) {
        auto window = Window::create({.title = "Penumbra", .width = mOptions.width, .height = mOptions.height}, mLog);
        if (window) {
            mWindow = std::move(*window);
        } else {
            mLog.warn("window", window.error().message + "; rendering headless instead");
            mHeadless = true;
        }
    }
    const bool ui = !mHeadless || mOptions.ui;
    if (ui) mEditor = std::make_unique<EditorUi>(mLog, mRegistry, mWindow.get());

    RenderConfig config{.window = mWindow.get(),
                        .width = mOptions.width,
                        .height = mOptions.height,
                        .validation = mOptions.validation,
                        .deviceSubstring = mOptions.device,
                        .ui = ui,
                        .vsync = mSettings.vsync,
                        .lightingProfiles = loadInstalledLightingProfiles(mLog),
                        .onFatal = [this](bool deviceLost) {
                            const char* why = deviceLost ? "the GPU device was lost" : "out of memory";
                            if (mRender && mLoaded.camera) writeRecovery(why); // a scene is open
                            else std::fprintf(stderr, "penumbra: %s during start-up\n", why);
                            std::fflush(nullptr);
                            std::_Exit(deviceLost ? kExitDeviceLost : kExitOutOfMemory);
                        }};
    auto render = RenderContext::create(config, mLog);
    if (!render) {
        std::fprintf(stderr, "penumbra: %s\n", render.error().message.c_str());
        return render.error().message.rfind("--", 0) == 0 ? kExitUsage : kExitFailure;
    }
    mRender = std::move(*render);
    if (!switchScene(mOptions.scene)) return kExitUsage;
    offerRecovery();
    for (const auto& [key, value] : mOptions.sets) (void)mRegistry.set(key, value);
    return kExitSuccess;
}

bool App::switchScene(const std::string& name) {
    // A scene starts from default settings plus its own; a failed load restores the old ones.
    const RenderSettings previousSettings = mSettings;
    const CameraSettings previousCamera = mCameraSettings;
    mSettings = RenderSettings{};
    mCameraSettings = CameraSettings{};
    SceneSource source;
    auto loaded = loadScene(name, mScene, *mRender, mRegistry, mLog, source, &mSettings.water);
    if (!loaded) {
        mSettings = previousSettings;
        mCameraSettings = previousCamera;
        std::fprintf(stderr, "penumbra: %s\n", loaded.error().message.c_str());
        mLog.error("scene", loaded.error().message);
        return false;
    }
    mRender->waitIdle();
    mReference.reset(*mRender);
    releaseScene(mLoaded, mScene, *mRender);
    mLoaded = std::move(*loaded);
    mSource = std::move(source);
    // Built-in scenes carry their settings in code (scene files apply theirs while loading).
    for (const auto& [key, value] : mLoaded.settings)
        if (Status s = mRegistry.set(key, value); !s) mLog.warn("scene", s.error().message);
    mCamera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
    mQualityApplied = false; // the new scene's budget is looked up again on the next frame
    mSceneNames = availableScenes();
    if (mEditor) mEditor->sceneLoaded();
    mLog.info("scene", "loaded scene '" + name + "'");
    return true;
}

App::FrameResult App::frame(uint64_t index, bool last) {
    const double wallNow = nowSeconds();
    const double realDt = mLastFrameSeconds > 0 ? wallNow - mLastFrameSeconds : kFixedDt;
    mLastFrameSeconds = wallNow;
    const double dt = mOptions.time ? kFixedDt : realDt;
    const double t = simulationTime(index);
    EditorRequests requests;

    if (mWindow) {
        mWindow->pollEvents();
        if (mWindow->minimized()) {
            mWindow->waitEvents();
            return FrameResult::Skipped;
        }
        if (mWindow->consumeResized()) mRender->notifyWindowResized();
        if (mWindow->keyPressed(Key::F1) && mEditor) mEditor->toggle();
        // Esc also ends a text edit in the editor; only outside one does it quit.
        if (mWindow->keyPressed(Key::Escape) && !mWindow->uiCapturesKeyboard()) mWindow->requestClose();
        requests.reloadShaders = mWindow->keyPressed(Key::F5);
        requests.screenshot = mWindow->keyPressed(Key::F12);
        if (index % 30 == 0) mRender->reloadChangedShaders();
    }

    if (mSettings.qualityAuto && !mQualityApplied) applyQualityAuto();
    mQualityApplied = mSettings.qualityAuto;
    aimSun(mScene, mLoaded.sun, sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
    mCamera.update(mWindow.get(), dt, CameraController::Mode(mCameraSettings.mode), mCameraSettings.moveSpeed);
    if (Transform* ct = mScene.get<Transform>(mLoaded.camera)) mCamera.apply(*ct);
    if (Camera* cam = mScene.get<Camera>(mLoaded.camera)) cam->verticalFovRad = glm::radians(mCameraSettings.verticalFovDeg);
    if (mLoaded.update) mLoaded.update(mScene, mSettings, t);
    mScene.updateTransforms(t, dt);

    // The editor edits the scene before it is extracted, so this frame draws the result.
    const RenderStats before = mRender->stats();
    const ReferenceStatus reference = mReference.status();
    if (mEditor) {
        UiFrameInput in{.stats = &before,
                        .cpuMs = mCpuMs.empty() ? 0.0 : mCpuMs.back(),
                        .fps = realDt > 0 ? 1.0 / realDt : 0.0,
                        .deviceName = mRender->deviceName(),
                        .scenes = mSceneNames,
                        .currentScene = mLoaded.name,
                        .scenePath = mSource.path,
                        .reference = &reference};
        EditorScene target{mScene, *mRender, mLoaded};
        mEditor->build(float(dt), mRender->targetWidth(), mRender->targetHeight(), in, target);
        mUiMs.push_back(mEditor->lastBuildMs());
        EditorRequests asked = mEditor->takeRequests();
        asked.reloadShaders = asked.reloadShaders || requests.reloadShaders;
        asked.screenshot = asked.screenshot || requests.screenshot;
        requests = std::move(asked);
    }
    const float aspect = float(mRender->targetWidth()) / float(std::max(1u, mRender->targetHeight()));
    SceneView view = extractSceneView(mScene, mLoaded.camera, aspect, *mRender, t);

    const bool capture = last && !mOptions.screenshot.empty();
    const double cpuStart = nowSeconds();
    CaptureRequest read{.display = capture || requests.screenshot, .includeUi = capture && mOptions.ui};
    const RenderSettings drawWith = mReference.beforeFrame(requests.reference, *mRender, mSettings, read);
    const bool drawn = mRender->renderFrame(view, drawWith, read);
    if (drawn) mReference.afterFrame(*mRender, mScene, view, mSettings);
    mCpuMs.push_back((nowSeconds() - cpuStart) * 1000.0);
    if (drawn) mGpuMs.push_back(mRender->stats().gpuMs);
    if (mFirstFrameSeconds < 0) mFirstFrameSeconds = nowSeconds() - mStartSeconds;

    if (requests.screenshot && drawn) {
        auto shot = mActions.writeScreenshot(mRender->capturedDisplay());
        if (!shot) mLog.error("app", shot.error().message);
        if (mEditor) mEditor->setStatus(shot ? "wrote " + *shot : shot.error().message);
    }
    handleEditorRequests(requests);
    if (capture) {
        if (Status s = writePng(mOptions.screenshot, mRender->capturedDisplay()); !s) {
            std::fprintf(stderr, "penumbra: --screenshot: %s\n", s.error().message.c_str());
            return FrameResult::Failed;
        }
        mLog.info("app", "wrote " + mOptions.screenshot);
    }
    return drawn ? FrameResult::Drawn : FrameResult::Skipped;
}

void App::applyQualityAuto() {
    const std::string scene = "scene '" + mLoaded.name + "': quality.auto: ";
    if (!mLoaded.quality) {
        mLog.warn("quality", scene + "the scene states no accuracy budget; settings unchanged");
        return;
    }
    const std::string path = installedQualityProfilePath();
    auto profiles = loadQualityProfiles(path);
    if (!profiles) {
        mLog.warn("quality", scene + profiles.error().message + "; settings unchanged");
        return;
    }
    const SceneQualityProfile* profile = findQualityProfile(*profiles, mRender->deviceName(), mLoaded.name);
    if (!profile) {
        mLog.warn("quality", scene + "no profile for " + mRender->deviceName() + " in " + path +
                                 " (penumbra --bench quality --scene " + mLoaded.name + " --save-profile); settings unchanged");
        return;
    }
    const auto choice = cheapestWithin(*profile, *mLoaded.quality);
    if (!choice) {
        mLog.warn("quality", scene + "no measured setting meets the budget; settings unchanged");
        return;
    }
    std::string chosen;
    for (const auto& [key, value] : choice->settings) {
        if (Status s = mRegistry.set(key, value); !s) {
            mLog.warn("quality", scene + s.error().message);
            continue;
        }
        chosen += (chosen.empty() ? "" : " ") + key + "=" + value;
    }
    char figures[160];
    std::snprintf(figures, sizeof figures, " (%.2f ms, misclassification %.3g, PSNR %.1f dB when measured on %ux%u)",
                  choice->gpuMs, choice->misclassification, choice->psnrDb, profile->width, profile->height);
    mLog.info("quality", scene + chosen + figures);
}

Result<size_t> App::saveScene(const std::string& path) {
    const EditorScene target{mScene, *mRender, mLoaded};
    const bool fly = CameraController::Mode(mCameraSettings.mode) == CameraController::Mode::Fly;
    auto saved = mActions.save(path, target, mSource, EditorActions::describeCamera(mCamera, fly));
    if (!saved) return saved;
    if (mEditor) mEditor->sceneSaved();
    mSceneNames = availableScenes();
    mRecovery.discard(mLoaded.name); // what it held is in the user's file now
    return saved;
}

void App::handleEditorRequests(const EditorRequests& r) {
    if (r.reloadShaders) {
        mRender->reloadChangedShaders();
        mLog.info("app", "reloaded changed shaders");
    }
    std::string status;
    if (r.save || !r.saveAs.empty()) {
        const std::string path = r.saveAs.empty() ? mSource.path : r.saveAs;
        auto saved = path.empty() ? Result<size_t>(Error{"'" + mLoaded.name + "' has no file: use Save as"})
                                  : saveScene(path);
        if (!saved) mLog.error("scene", saved.error().message);
        if (!saved) status = "save failed: " + saved.error().message;
        else status = "saved " + path;
        if (saved && *saved) status += "; " + std::to_string(*saved) + " entities lost their mesh (see the console)";
    }
    // Reload reads the file again (a built-in scene is rebuilt), discarding unsaved edits.
    std::string open = r.open;
    if (open.empty() && r.reload) open = mSource.path.empty() ? mLoaded.name : mSource.path;
    if (!open.empty()) {
        const uint64_t warnings = mLog.count(LogLevel::Warning);
        status = switchScene(open) ? "opened " + open : "could not open " + open + " (see the console)";
        // E.g. a model that changed since the scene was saved: its stale overrides were skipped.
        if (const uint64_t more = mLog.count(LogLevel::Warning) - warnings; more > 0)
            status += "; " + std::to_string(more) + " warning(s), see the console";
    }
    if (mEditor && !status.empty()) mEditor->setStatus(status);
}

void App::reportTimings() const {
    // Frame 0 pays for pipeline creation and the first upload; the figures skip it.
    const size_t skip = mCpuMs.size() > 2 ? 1 : 0;
    std::printf("penumbra: %zu frames on %s at %ux%u, first frame %.0f ms after start\n", mCpuMs.size(),
                mRender->deviceName().c_str(), mRender->targetWidth(), mRender->targetHeight(),
                mFirstFrameSeconds * 1000.0);
    std::printf("  cpu frame (record+submit+wait) median %.2f ms\n",
                median(std::vector<double>(mCpuMs.begin() + long(skip), mCpuMs.end())));
    if (mUiMs.size() > skip)
        std::printf("  editor UI build median %.3f ms, max %.3f ms\n",
                    median(std::vector<double>(mUiMs.begin() + long(skip), mUiMs.end())),
                    *std::max_element(mUiMs.begin() + long(skip), mUiMs.end()));
    for (size_t p = 0; p < size_t(PassId::Count); ++p) {
        std::vector<double> v;
        for (size_t i = skip; i < mGpuMs.size(); ++i)
            if (mGpuMs[i][p] >= 0) v.push_back(mGpuMs[i][p]);
        if (v.empty()) std::printf("  gpu %-8s skipped\n", passName(PassId(p)));
        else std::printf("  gpu %-8s median %.3f ms (%zu frames)\n", passName(PassId(p)), median(v), v.size());
    }
    const RenderStats s = mRender->stats();
    std::printf("  point/spot lights: %u via %s", s.lightCount, lightPipelineName(s.lightPipeline));
    if (s.lightListCapacity > 0)
        std::printf(" (lists of %u, most lights in one cell %u, %u cells overflowed)", s.lightListCapacity,
                    s.lightMaxPerCell, s.lightOverflowCells);
    std::printf("\n");
    for (PassId p : {PassId::Shadow, PassId::Prepass, PassId::Scene}) {
        const PassDraws& d = s.passDraws[size_t(p)];
        std::printf("  draws %-8s (last frame) %u items in %u calls, %u culled\n", passName(p), d.items, d.calls, d.culled);
    }
    std::printf("  shadow map rendered in %llu of %zu frames (static shadows are cached; --set shadow.cache=false)\n",
                static_cast<unsigned long long>(mRender->stats().shadowRenders), mCpuMs.size());
    std::printf("  device memory %.1f MiB used, %.1f MiB reserved; shaders: %llu from cache, %llu compiled\n",
                s.deviceMemoryUsed / 1048576.0, s.deviceMemoryReserved / 1048576.0,
                static_cast<unsigned long long>(s.shaderCacheHits), static_cast<unsigned long long>(s.shaderCompiles));
}

void App::writeRecovery(const char* why) {
    const bool fly = CameraController::Mode(mCameraSettings.mode) == CameraController::Mode::Fly;
    auto path = mActions.saveRecovery(mRecovery, EditorScene{mScene, *mRender, mLoaded},
                                      EditorActions::describeCamera(mCamera, fly));
    if (path) std::fprintf(stderr, "penumbra: %s: the scene was autosaved to %s\n", why, path->c_str());
    else std::fprintf(stderr, "penumbra: %s: recovery autosave failed: %s\n", why, path.error().message.c_str());
}

void App::offerRecovery() {
    const auto pending = mRecovery.pending();
    if (pending.empty()) return;
    const std::string msg = "a recovery autosave from an interrupted session exists: " + pending.front() +
                            " (open it with --scene " + pending.front() + " or Scene > Open)";
    mLog.warn("scene", msg);
    if (mEditor) mEditor->setStatus(msg);
}

int App::run() {
    if (int rc = init(); rc != kExitSuccess) return rc;
    const uint64_t frames = mOptions.frames ? *mOptions.frames : (mHeadless ? kDefaultHeadlessFrames : 0);
    bool ok = true;
    bool interrupted = false;
    for (uint64_t i = 0; frames == 0 || i < frames; ++i) {
        if (mWindow && mWindow->shouldClose()) break;
        if (shutdownRequested()) {
            mRender->waitIdle();
            writeRecovery(shutdownSignal() == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)");
            interrupted = true;
            break;
        }
        const bool last = frames != 0 && i + 1 == frames;
        const FrameResult r = frame(i, last);
        if (r == FrameResult::Failed) {
            ok = false;
            break;
        }
        // A frame that was not drawn (minimised window) does not count toward --frames.
        if (r == FrameResult::Skipped && frames != 0 && !(mWindow && mWindow->shouldClose())) --i;
    }
    mRender->waitIdle();
    reportTimings();
    if (interrupted) return kExitInterrupted;
    if (mRender->validationMessageCount() > 0) {
        std::fprintf(stderr, "penumbra: %llu validation message(s)\n",
                     static_cast<unsigned long long>(mRender->validationMessageCount()));
        return kExitValidation;
    }
    return ok ? kExitSuccess : kExitFailure;
}

} // namespace penumbra
