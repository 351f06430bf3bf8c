// SPDX-License-Identifier: MIT
#include "app/EditorSceneMenu.h"

#include "app/EditorUi.h"

#include <imgui.h>

#include <cstdio>

namespace penumbra {

float EditorSceneMenu::draw(const UiFrameInput& in, EditorState& state, bool& visible, bool& referenceOpen) {
    if (in.scenePath != mLastScenePath) {
        mLastScenePath = in.scenePath;
        const std::string suggestion = in.scenePath.empty() ? in.currentScene + ".json" : in.scenePath;
        std::snprintf(mSavePath, sizeof mSavePath, "%s", suggestion.c_str());
    }
    float height = 0.0f;
    if (ImGui::BeginMainMenuBar()) {
        height = ImGui::GetWindowSize().y;
        if (ImGui::BeginMenu("Scene")) {
            if (ImGui::BeginMenu("Open")) {
                for (const std::string& s : in.scenes) {
                    if (!ImGui::MenuItem(s.c_str(), nullptr, s == in.currentScene)) continue;
                    if (state.dirty) {
                        mConfirmOpen = s;
                        mOpenConfirm = true;
                    } else {
                        state.requests.open = s;
                    }
                }
                ImGui::EndMenu();
            }
            if (ImGui::MenuItem("Reload", nullptr, false)) {
                if (state.dirty) {
                    mConfirmOpen.clear();
                    mOpenConfirm = true;
                } else {
                    state.requests.reload = true;
                }
            }
            ImGui::Separator();
            if (ImGui::MenuItem("Save", nullptr, false, !in.scenePath.empty())) state.requests.save = true;
            if (in.scenePath.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
                ImGui::SetTooltip("a built-in scene has no file: use Save as");
            if (ImGui::MenuItem("Save as...")) mOpenSaveAs = true;
            ImGui::Separator();
            if (ImGui::MenuItem("Reload shaders", "F5")) state.requests.reloadShaders = true;
            if (ImGui::MenuItem("Screenshot", "F12")) state.requests.screenshot = true;
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Edit")) {
            if (ImGui::MenuItem("Undo", "Ctrl+Z", false, state.canUndo)) state.undo = true;
            if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, state.canRedo)) state.redo = true;
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("View")) {
            if (ImGui::MenuItem("Editor", "F1", visible)) visible = !visible;
            if (ImGui::MenuItem("Reference", nullptr, referenceOpen)) referenceOpen = !referenceOpen;
            ImGui::EndMenu();
        }
        ImGui::Separator();
        ImGui::Text("%s", in.currentScene.c_str());
        if (state.dirty) {
            ImGui::SameLine(0.0f, 2.0f);
            ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "*");
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("unsaved changes");
        }
        ImGui::TextDisabled("%s", in.scenePath.empty() ? "(built-in, no file)" : in.scenePath.c_str());
        if (!state.status.empty()) {
            ImGui::Separator();
            ImGui::TextUnformatted(state.status.c_str());
        }
        ImGui::EndMainMenuBar();
    }
    // Popups opened from a menu must be opened outside it, at the same ID stack level as Begin.
    if (mOpenSaveAs) ImGui::OpenPopup("Save scene as");
    if (mOpenConfirm) ImGui::OpenPopup("Discard changes?");
    mOpenSaveAs = mOpenConfirm = false;
    saveAsPopup(state);
    confirmPopup(state);
    return height;
}

void EditorSceneMenu::saveAsPopup(EditorState& state) {
    if (!ImGui::BeginPopupModal("Save scene as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("A .json scene file (an existing one is kept as .bak):");
    ImGui::SetNextItemWidth(420.0f);
    const bool enter = ImGui::InputText("##path", mSavePath, sizeof mSavePath, ImGuiInputTextFlags_EnterReturnsTrue);
    if ((ImGui::Button("Save") || enter) && mSavePath[0]) {
        state.requests.saveAs = mSavePath;
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void EditorSceneMenu::confirmPopup(EditorState& state) {
    if (!ImGui::BeginPopupModal("Discard changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("The scene has unsaved changes.");
    ImGui::Text("%s discards them.", mConfirmOpen.empty() ? "Reloading" : ("Opening '" + mConfirmOpen + "'").c_str());
    if (ImGui::Button("Discard")) {
        if (mConfirmOpen.empty()) state.requests.reload = true;
        else state.requests.open = mConfirmOpen;
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

} // namespace penumbra
