// SPDX-License-Identifier: MIT
#include "app/EditorScript.h"

#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"

namespace penumbra {
namespace {

Status fromBool(bool ok, const EditorState& state) { return ok ? Status{} : Status{Error{state.status}}; }

} // namespace

void EditorScript::runNext(EditorCommands& commands, EditorState& state, ParameterRegistry& registry) {
    if (mActions.empty()) return;
    const EditorAction action = std::move(mActions.front());
    mActions.pop_front();
    const size_t index = mRun++;
    if (Status s = run(action, commands, state, registry); !s)
        mErrors.push_back("action " + std::to_string(index) + ": " + s.error().message);
}

Status EditorScript::run(const EditorAction& a, EditorCommands& commands, EditorState& state,
                         ParameterRegistry& registry) {
    using Kind = EditorAction::Kind;
    const Entity selected = state.selected;
    switch (a.kind) {
    case Kind::Select: {
        const Entity e = commands.find(a.text);
        if (!e) return Error{"no entity named '" + a.text + "'"};
        commands.select(e);
        return {};
    }
    case Kind::Rename: return fromBool(commands.rename(selected, a.text), state);
    case Kind::SetPosition: return fromBool(commands.setPosition(selected, a.value), state);
    case Kind::SetRotation: return fromBool(commands.setRotationDegrees(selected, a.value), state);
    case Kind::SetScale: return fromBool(commands.setScale(selected, a.value), state);
    case Kind::SetCastShadows: return fromBool(commands.setCastShadows(selected, a.flag), state);
    case Kind::SetBaseColor: {
        const SceneMaterial* m = commands.scene().hierarchy.get<SceneMaterial>(selected);
        MaterialDescription d = m ? m->desc : MaterialDescription{.name = "default"};
        d.baseColor = a.value;
        return commands.setMaterial(selected, d);
    }
    case Kind::SetParameter:
        if (Status s = registry.set(a.text, a.other); !s) return s;
        commands.markDirty();
        return {};
    case Kind::Create: {
        auto e = commands.create(a.shape, selected);
        return e ? Status{} : Status{e.error()};
    }
    case Kind::Duplicate: {
        auto e = commands.duplicate(selected);
        return e ? Status{} : Status{e.error()};
    }
    case Kind::Delete: return fromBool(commands.destroy(selected), state);
    case Kind::Reparent: {
        const Entity child = commands.find(a.text);
        const Entity parent = a.other.empty() ? Entity{} : commands.find(a.other);
        if (!child) return Error{"no entity named '" + a.text + "'"};
        if (!a.other.empty() && !parent) return Error{"no entity named '" + a.other + "'"};
        return fromBool(commands.reparent(child, parent), state);
    }
    case Kind::AddComponent: return commands.addComponent(selected, a.component);
    case Kind::RemoveComponent: return fromBool(commands.removeComponent(selected, a.component), state);
    case Kind::Save: state.requests.save = true; return {};
    case Kind::SaveAs: state.requests.saveAs = a.text; return {};
    case Kind::Reload: state.requests.reload = true; return {};
    case Kind::Open: state.requests.open = a.text; return {};
    case Kind::Screenshot: state.requests.screenshot = true; return {};
    case Kind::ReloadShaders: state.requests.reloadShaders = true; return {};
    case Kind::TraceReference:
        state.requests.reference.start = true;
        state.requests.reference.samples = uint32_t(a.value.x);
        return {};
    case Kind::ShowReference: state.requests.reference.show = ReferenceDisplay(int(a.value.x)); return {};
    case Kind::Undo:
        if (!state.canUndo) return Error{"nothing to undo"};
        state.undo = true;
        return {};
    case Kind::Redo:
        if (!state.canRedo) return Error{"nothing to redo"};
        state.redo = true;
        return {};
    case Kind::AddModel: {
        auto e = commands.addModel(a.text, selected);
        return e ? Status{} : Status{e.error()};
    }
    }
    return {};
}

} // namespace penumbra
