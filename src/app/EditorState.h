// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "app/ReferenceRequest.h"
#include "penumbra/hierarchy/Entity.h"

#include <string>
#include <vector>

namespace penumbra {

class HierarchyContext;
class RenderContext;

// What the editor asks the application to do after this frame's UI; see App::handleEditorRequests.
struct EditorRequests {
    std::string open;   // scene name or .json path to switch to
    std::string saveAs; // path to save the current scene to
    bool save = false;  // save to the file the scene came from
    bool reload = false;
    bool screenshot = false;
    bool reloadShaders = false;
    ReferenceRequest reference; // the Reference window (ReferencePreview carries it out)
};

// The scene the editor works on; the application owns all three.
struct EditorScene {
    HierarchyContext& hierarchy;
    RenderContext& render;
    LoadedScene& loaded;
};

// A fixed window's place on screen, in pixels.
struct EditorRect {
    float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};

// Editor state shared by its windows.
struct EditorState {
    Entity selected;
    bool dirty = false; // unsaved changes: parameters, transforms, the hierarchy, materials
    bool pendingEdit = false; // an edit since the last undo step was recorded (EditorHistory)
    bool undo = false, redo = false; // asked for this frame (Edit menu, keys, EditorScript)
    bool canUndo = false, canRedo = false;
    // GPU resources an edit stopped using; EditorHistory destroys them once no undo step needs them.
    std::vector<MeshHandle> retiredMeshes;
    std::vector<MaterialHandle> retiredMaterials;
    EditorRequests requests;
    std::string status; // last outcome shown in the menu bar
};

} // namespace penumbra
