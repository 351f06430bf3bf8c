// SPDX-License-Identifier: MIT
#include "app/EditorUi.h"

#include "app/EditorCommands.h"
#include "penumbra/window/Window.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kMargin = 6.0f;
constexpr float kLeftWidth = 300.0f;
constexpr float kRightWidth = 360.0f;
constexpr float kStatsHeight = 226.0f;
constexpr float kConsoleHeight = 180.0f;
constexpr float kReferenceHeight = 128.0f;

// Left column: stats over the hierarchy; right column: options over the inspector; the console
// along the bottom between them, so the middle of the view stays free.
struct Layout {
    EditorRect stats, hierarchy, options, inspector, console, reference;

    Layout(float width, float height, float top) {
        const float y0 = top + kMargin;
        const float usable = std::max(height - y0 - kMargin, 100.0f);
        const float rightX = std::max(width - kRightWidth - kMargin, kLeftWidth + 2 * kMargin);
        stats = {kMargin, y0, kLeftWidth, kStatsHeight};
        hierarchy = {kMargin, y0 + kStatsHeight + kMargin, kLeftWidth,
                     std::max(usable - kStatsHeight - kMargin, 60.0f)};
        const float optionsHeight = std::floor(usable * 0.42f);
        options = {rightX, y0, kRightWidth, optionsHeight};
        inspector = {rightX, y0 + optionsHeight + kMargin, kRightWidth, usable - optionsHeight - kMargin};
        const float consoleX = kLeftWidth + 2 * kMargin;
        console = {consoleX, height - kConsoleHeight - kMargin, std::max(rightX - consoleX - kMargin, 200.0f),
                   kConsoleHeight};
        // Top middle, over the view, as narrow as it can be.
        reference = {consoleX, y0, std::min(std::max(rightX - consoleX - kMargin, 200.0f), 420.0f), kReferenceHeight};
    }
};

} // namespace

EditorUi::EditorUi(Log& log, ParameterRegistry& registry, Window* window)
    : mLog(log), mRegistry(registry), mWindow(window), mOptions(registry), mConsole(log) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // fixed layout; no imgui.ini written into the user's folder
    ImGui::StyleColorsDark();
    if (mWindow) mWindow->initImGui();
}

EditorUi::~EditorUi() {
    if (mWindow) mWindow->shutdownImGui();
    ImGui::DestroyContext();
}

EditorRequests EditorUi::takeRequests() {
    EditorRequests r = std::move(mState.requests);
    mState.requests = EditorRequests{};
    return r;
}

void EditorUi::sceneLoaded() {
    mState.selected = {};
    mState.dirty = false;
    mState.pendingEdit = false;
    mState.retiredMeshes.clear(); // released with the scene they belonged to
    mState.retiredMaterials.clear();
    mHistory.clear();
}

void EditorUi::build(float dt, uint32_t width, uint32_t height, const UiFrameInput& in, EditorScene& scene) {
    const auto start = std::chrono::steady_clock::now();
    ImGuiIO& io = ImGui::GetIO();
    if (mWindow) {
        mWindow->newImGuiFrame();
    } else {
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
    }
    ImGui::NewFrame();
    EditorCommands commands(scene, mState, mLog);
    if (!scene.hierarchy.isAlive(mState.selected)) mState.selected = {};
    mScript.runNext(commands, mState, mRegistry);
    if (mState.requests.reference.start || mState.requests.reference.show) mReference.open() = true;
    if (mVisible) {
        const float top = mMenu.draw(in, mState, mVisible, mReference.open());
        const Layout layout(io.DisplaySize.x, io.DisplaySize.y, top);
        mStats.draw(layout.stats, in, mLastBuildMs);
        mHierarchy.draw(layout.hierarchy, commands);
        mOptions.draw(layout.options, commands);
        mInspector.draw(layout.inspector, commands);
        mConsole.draw(layout.console);
        mReference.draw(layout.reference, in.reference, mState);
    }
    // Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y), outside text fields.
    if (!io.WantTextInput && io.KeyCtrl) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) (io.KeyShift ? mState.redo : mState.undo) = true;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false)) mState.redo = true;
    }
    // A drag or text edit in progress is one step, recorded when it ends.
    if (!ImGui::IsAnyItemActive()) mHistory.record(scene, mState, mRegistry);
    if (mState.undo) mState.status = mHistory.undo(scene, mState, mRegistry) ? "undone" : "nothing to undo";
    if (mState.redo) mState.status = mHistory.redo(scene, mState, mRegistry) ? "redone" : "nothing to redo";
    mState.undo = mState.redo = false;
    ImGui::Render();
    mLastBuildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace penumbra
