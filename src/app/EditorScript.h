// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorCommands.h"
#include "app/ReferenceRequest.h"
#include "penumbra/core/ParameterRegistry.h"

#include <glm/glm.hpp>

#include <deque>
#include <string>
#include <vector>

namespace penumbra {

struct EditorAction {
    enum class Kind : uint8_t {
        Select,
        Rename,
        SetPosition,
        SetRotation,
        SetScale,
        SetBaseColor,
        SetCastShadows,
        SetParameter,
        Create,
        Duplicate,
        Delete,
        Reparent,
        AddComponent,
        RemoveComponent,
        Save,
        SaveAs,
        Reload,
        Open,
        Screenshot,
        ReloadShaders,
        TraceReference,
        ShowReference,
        Undo,
        Redo,
        AddModel,
    };
    Kind kind = Kind::Select;
    std::string text;  // entity name, new name, path, scene or parameter key
    std::string other; // Reparent: the new parent's name (empty: root); SetParameter: the value
    glm::vec3 value{0.0f};
    bool flag = false;
    EditorShape shape = EditorShape::Empty;
    EditorComponent component = EditorComponent::Transform;
};

// A queue of editor actions, run one per EditorUi::build() before the windows are drawn, through
// the same EditorCommands and requests the widgets use: what a user clicking through the editor
// would do, for tests and automation. Entity-level actions apply to the selection.
class EditorScript {
public:
    EditorScript& select(std::string name) {
        return push({.kind = EditorAction::Kind::Select, .text = std::move(name)});
    }
    EditorScript& rename(std::string name) {
        return push({.kind = EditorAction::Kind::Rename, .text = std::move(name)});
    }
    EditorScript& setPosition(glm::vec3 v) { return push({.kind = EditorAction::Kind::SetPosition, .value = v}); }
    EditorScript& setRotation(glm::vec3 degrees) {
        return push({.kind = EditorAction::Kind::SetRotation, .value = degrees});
    }
    EditorScript& setScale(glm::vec3 v) { return push({.kind = EditorAction::Kind::SetScale, .value = v}); }
    EditorScript& setBaseColor(glm::vec3 c) { return push({.kind = EditorAction::Kind::SetBaseColor, .value = c}); }
    EditorScript& setCastShadows(bool on) { return push({.kind = EditorAction::Kind::SetCastShadows, .flag = on}); }
    EditorScript& setParameter(std::string key, std::string value) {
        return push({.kind = EditorAction::Kind::SetParameter, .text = std::move(key), .other = std::move(value)});
    }
    // Under the selection.
    EditorScript& create(EditorShape shape) { return push({.kind = EditorAction::Kind::Create, .shape = shape}); }
    EditorScript& duplicate() { return push({.kind = EditorAction::Kind::Duplicate}); }
    EditorScript& remove() { return push({.kind = EditorAction::Kind::Delete}); }
    // Drags `child` onto `parent` (empty: onto the root area).
    EditorScript& reparent(std::string child, std::string parent) {
        return push({.kind = EditorAction::Kind::Reparent, .text = std::move(child), .other = std::move(parent)});
    }
    EditorScript& addComponent(EditorComponent c) {
        return push({.kind = EditorAction::Kind::AddComponent, .component = c});
    }
    EditorScript& removeComponent(EditorComponent c) {
        return push({.kind = EditorAction::Kind::RemoveComponent, .component = c});
    }
    EditorScript& save() { return push({.kind = EditorAction::Kind::Save}); }
    EditorScript& saveAs(std::string path) {
        return push({.kind = EditorAction::Kind::SaveAs, .text = std::move(path)});
    }
    EditorScript& reload() { return push({.kind = EditorAction::Kind::Reload}); }
    EditorScript& open(std::string scene) { return push({.kind = EditorAction::Kind::Open, .text = std::move(scene)}); }
    EditorScript& screenshot() { return push({.kind = EditorAction::Kind::Screenshot}); }
    EditorScript& reloadShaders() { return push({.kind = EditorAction::Kind::ReloadShaders}); }
    // The Reference window's "Trace view" at `samples` per pixel, and its display choice.
    EditorScript& traceReference(uint32_t samples) {
        return push({.kind = EditorAction::Kind::TraceReference, .value = glm::vec3(float(samples))});
    }
    EditorScript& showReference(ReferenceDisplay display) {
        return push({.kind = EditorAction::Kind::ShowReference, .value = glm::vec3(float(display))});
    }

    // Edit > Undo / Redo.
    EditorScript& undo() { return push({.kind = EditorAction::Kind::Undo}); }
    EditorScript& redo() { return push({.kind = EditorAction::Kind::Redo}); }
    // A glTF model under the selection (EditorCommands::addModel).
    EditorScript& addModel(std::string path) {
        return push({.kind = EditorAction::Kind::AddModel, .text = std::move(path)});
    }

    bool empty() const { return mActions.empty(); }
    size_t size() const { return mActions.size(); }
    // Runs the first queued action; a failure is recorded in errors() and the queue goes on.
    void runNext(EditorCommands& commands, EditorState& state, ParameterRegistry& registry);
    // "action N: reason" for every action that failed.
    const std::vector<std::string>& errors() const { return mErrors; }

private:
    EditorScript& push(EditorAction action) {
        mActions.push_back(std::move(action));
        return *this;
    }
    Status run(const EditorAction& action, EditorCommands& commands, EditorState& state, ParameterRegistry& registry);

    std::deque<EditorAction> mActions;
    std::vector<std::string> mErrors;
    size_t mRun = 0;
};

} // namespace penumbra
