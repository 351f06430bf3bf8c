// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorConsole.h"
#include "app/EditorHierarchy.h"
#include "app/EditorHistory.h"
#include "app/EditorInspector.h"
#include "app/EditorOptions.h"
#include "app/EditorReference.h"
#include "app/EditorSceneMenu.h"
#include "app/EditorScript.h"
#include "app/EditorState.h"
#include "app/EditorStats.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/render/RenderContext.h"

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
    const ReferenceStatus* reference = nullptr; // the Reference window's trace; null: none
};

// The ImGui editor (docs/editor.md): a menu bar and fixed windows (ImGui 1.86: no docking) for
// stats, rendering options, the hierarchy, the inspector and the console. Owns the ImGui context.
// Edits go through EditorCommands; what only the application can do (switch, save, reload,
// screenshot, shader reload) comes back from takeRequests().
class EditorUi {
public:
    EditorUi(Log& log, ParameterRegistry& registry, Window* window);
    ~EditorUi();
    EditorUi(const EditorUi&) = delete;
    EditorUi& operator=(const EditorUi&) = delete;

    // Runs the next scripted action, builds the UI for this frame and ends it with ImGui::Render();
    // the overlay pass draws it. Call after updateTransforms() and before extractSceneView(), so
    // that the frame draws what the edits left.
    void build(float dt, uint32_t width, uint32_t height, const UiFrameInput& in, EditorScene& scene);
    // This frame's requests; cleared by the call.
    EditorRequests takeRequests();
    // A new scene is shown: no selection, no unsaved changes.
    void sceneLoaded();
    // The scene was written to its file: the current undo step is the saved one.
    void sceneSaved() { mHistory.markSaved(mState); }
    const EditorHistory& history() const { return mHistory; }
    bool dirty() const { return mState.dirty; }
    Entity selected() const { return mState.selected; }
    void setStatus(std::string status) { mState.status = std::move(status); }
    const std::string& status() const { return mState.status; }
    // Queue actions here; each build() runs one.
    EditorScript& script() { return mScript; }
    // Wall time of the last build() in milliseconds.
    double lastBuildMs() const { return mLastBuildMs; }
    bool visible() const { return mVisible; }
    void toggle() { mVisible = !mVisible; }

private:
    Log& mLog;
    ParameterRegistry& mRegistry;
    Window* mWindow;
    bool mVisible = true;
    EditorState mState;
    EditorHistory mHistory;
    EditorScript mScript;
    EditorSceneMenu mMenu;
    EditorStats mStats;
    EditorOptions mOptions;
    EditorHierarchy mHierarchy;
    EditorInspector mInspector;
    EditorConsole mConsole;
    EditorReference mReference;
    double mLastBuildMs = 0.0;
};

} // namespace penumbra
