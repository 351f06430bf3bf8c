// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"

#include <string>

namespace penumbra {

struct UiFrameInput;

// The main menu bar: Scene (open, reload, save, save as, reload shaders, screenshot), View, and
// the scene's name with a '*' while it has unsaved changes, then the last status. Opening or
// reloading over unsaved changes asks first. Everything it does is a request in state.requests.
class EditorSceneMenu {
public:
    // Returns the bar's height in pixels; `visible` is the editor's F1 toggle.
    // `referenceOpen`: the Reference window's visibility (View > Reference).
    float draw(const UiFrameInput& in, EditorState& state, bool& visible, bool& referenceOpen);

private:
    void saveAsPopup(EditorState& state);
    void confirmPopup(EditorState& state);

    char mSavePath[512] = {};
    std::string mLastScenePath = "\x01"; // differs from every path, so the first frame fills mSavePath
    bool mOpenSaveAs = false;
    bool mOpenConfirm = false;
    std::string mConfirmOpen; // scene to open once confirmed; empty: reload
};

} // namespace penumbra
