// SPDX-License-Identifier: MIT
#pragma once
#include "app/CameraController.h"
#include "app/CommandLine.h"
#include "app/DemoScenes.h"
#include "app/EditorActions.h"
#include "app/EditorUi.h"
#include "app/ReferencePreview.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"
#include "penumbra/window/Window.h"

#include <memory>
#include <vector>

namespace penumbra {

// Owns the three contexts (Window, HierarchyContext, RenderContext) plus the editor, and runs
// the loop. run() returns the process exit code (see CommandLine.h).
class App {
public:
    explicit App(CommandLineOptions options);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    int run();

private:
    int init();
    enum class FrameResult { Drawn, Skipped, Failed };
    FrameResult frame(uint64_t index, bool last);
    bool switchScene(const std::string& name);
    // Returns how many entities lost a mesh the file format cannot describe.
    Result<size_t> saveScene(const std::string& path);
    // Switch, reload, save and shader reload for the editor (the screenshot is taken in frame()).
    void handleEditorRequests(const EditorRequests& requests);
    void reportTimings() const;
    // Recovery autosave of the live scene (on SIGTERM/SIGINT); never over the user's file.
    void writeRecovery(const char* why);
    void offerRecovery();
    // quality.auto: the cheapest shadow settings of this device's profile that meet the scene's budget.
    void applyQualityAuto();
    double simulationTime(uint64_t frameIndex) const;

    CommandLineOptions mOptions;
    Log mLog;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    ParameterRegistry mRegistry;
    EditorActions mActions{mLog, mRegistry};
    HierarchyContext mScene;
    std::unique_ptr<Window> mWindow;
    std::unique_ptr<EditorUi> mEditor;
    std::unique_ptr<RenderContext> mRender;
    ReferencePreview mReference; // the editor's Reference window
    LoadedScene mLoaded;
    SceneSource mSource;
    RecoveryStore mRecovery;
    CameraController mCamera;
    std::vector<std::string> mSceneNames; // availableScenes(), re-read after a switch or save
    bool mQualityApplied = false;         // quality.auto has chosen this scene's settings
    bool mHeadless = true;
    double mStartSeconds = 0.0;
    double mLastFrameSeconds = 0.0;
    double mFirstFrameSeconds = -1.0;
    std::vector<double> mCpuMs;
    std::vector<double> mUiMs; // EditorUi::build() per frame
    std::vector<std::array<double, size_t(PassId::Count)>> mGpuMs;
};

} // namespace penumbra
