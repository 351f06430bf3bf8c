// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"

#include <deque>
#include <string>
#include <vector>

namespace penumbra {

class Window;

struct UiFrameInput {
    const RenderStats* stats = nullptr;
    double cpuMs = 0.0;
    double fps = 0.0;
    std::string deviceName;
    std::vector<std::string> scenes;
    std::string currentScene;
    std::string scenePath; // file the scene came from; empty for built-in scenes
};

// The ImGui editor: stats, every registered parameter (grouped by key prefix), the log console,
// the entity hierarchy and the scene switcher. Owns the ImGui context. ImGui 1.86: fixed
// windows, no docking.
class EditorUi {
public:
    EditorUi(Log& log, ParameterRegistry& registry, Window* window);
    ~EditorUi();
    EditorUi(const EditorUi&) = delete;
    EditorUi& operator=(const EditorUi&) = delete;

    // Builds the UI for this frame and ends it with ImGui::Render(); the overlay pass draws it.
    void build(float dt, uint32_t width, uint32_t height, const UiFrameInput& in, HierarchyContext& scene);
    // Scene the user picked this frame, or empty.
    std::string takeSceneRequest();
    // Path the user asked to save the scene to this frame, or empty.
    std::string takeSaveRequest();
    void setStatus(std::string status) { mStatus = std::move(status); }
    bool visible() const { return mVisible; }
    void toggle() { mVisible = !mVisible; }

private:
    void statsWindow(const UiFrameInput& in);
    void optionsWindow(const UiFrameInput& in);
    void consoleWindow();
    void hierarchyWindow(HierarchyContext& scene);
    void hierarchyNode(HierarchyContext& scene, Entity e);
    bool parameterWidget(const Param& p);

    Log& mLog;
    ParameterRegistry& mRegistry;
    Window* mWindow;
    bool mVisible = true;
    std::string mSceneRequest;
    std::string mSaveRequest;
    std::string mStatus;
    char mSavePath[512] = {};
    std::string mLastScenePath;
    int mConsoleLevel = 0;
    char mConsoleFilter[128] = {};
    std::deque<float> mFrameTimes;
};

} // namespace penumbra
