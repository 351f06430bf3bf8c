// SPDX-License-Identifier: MIT
#include "app/EditorHierarchy.h"

#include "app/EditorCommands.h"
#include "penumbra/hierarchy/Components.h"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace penumbra {
namespace {

constexpr const char* kPayload = "PENUMBRA_ENTITY";

bool isAncestorOf(const HierarchyContext& h, Entity ancestor, Entity e) {
    for (Entity a = h.parent(e); a; a = h.parent(a))
        if (a == ancestor) return true;
    return false;
}

} // namespace

void EditorHierarchy::dropTarget(Entity parent) {
    if (!ImGui::BeginDragDropTarget()) return;
    if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kPayload)) {
        Entity dragged;
        std::memcpy(&dragged.bits, payload->Data, sizeof(dragged.bits));
        mDragged = dragged;
        mDropParent = parent;
        mDropped = true;
    }
    ImGui::EndDragDropTarget();
}

void EditorHierarchy::node(EditorCommands& commands, Entity e) {
    const HierarchyContext& h = commands.scene().hierarchy;
    const Entity selected = commands.state().selected;
    const std::string_view name = h.name(e);
    std::string label = name.empty() ? std::string("(unnamed)") : std::string(name);
    if (commands.sceneOwned(e)) label += "  [scene]";
    label += "##" + std::to_string(e.bits);
    const auto children = h.children(e);
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                               ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_DefaultOpen;
    if (children.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
    if (e == selected) flags |= ImGuiTreeNodeFlags_Selected;
    if (mRevealed != selected && selected && isAncestorOf(h, e, selected)) ImGui::SetNextItemOpen(true);
    const bool open = ImGui::TreeNodeEx(label.c_str(), flags);
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) commands.select(e);
    if (!commands.sceneOwned(e)) {
        if (ImGui::BeginDragDropSource()) {
            ImGui::SetDragDropPayload(kPayload, &e.bits, sizeof(e.bits));
            ImGui::Text("move '%s'", name.empty() ? "(unnamed)" : std::string(name).c_str());
            ImGui::EndDragDropSource();
        }
        dropTarget(e);
    }
    if (open) {
        for (Entity c : children) node(commands, c);
        ImGui::TreePop();
    }
}

void EditorHierarchy::draw(const EditorRect& rect, EditorCommands& commands) {
    HierarchyContext& h = commands.scene().hierarchy;
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    ImGui::Begin("Hierarchy", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    const Entity selected = commands.state().selected;
    if (ImGui::Button("Create")) ImGui::OpenPopup("create");
    if (ImGui::BeginPopup("create")) {
        const std::pair<const char*, EditorShape> shapes[] = {{"Empty", EditorShape::Empty},
                                                              {"Cube", EditorShape::Cube},
                                                              {"Sphere", EditorShape::Sphere},
                                                              {"Plane", EditorShape::Plane},
                                                              {"Quad", EditorShape::Quad}};
        ImGui::TextDisabled("%s", selected && !commands.sceneOwned(selected) ? "under the selection" : "as a root");
        for (const auto& [label, shape] : shapes)
            if (ImGui::Selectable(label)) (void)commands.create(shape, selected);
        ImGui::EndPopup();
    }
    const bool structural = selected && !commands.sceneOwned(selected);
    ImGui::SameLine();
    ImGui::BeginDisabled(!structural);
    if (ImGui::Button("Duplicate")) (void)commands.duplicate(selected);
    ImGui::SameLine();
    if (ImGui::Button("Delete")) commands.destroy(selected);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%zu entities", h.entityCount());
    ImGui::Separator();

    ImGui::BeginChild("tree");
    mDropped = false;
    for (Entity e : h.roots()) node(commands, e);
    mRevealed = commands.state().selected;
    // The rest of the child window takes drops that make the dragged entity a root.
    const ImVec2 rest = ImGui::GetContentRegionAvail();
    ImGui::InvisibleButton("##root-drop", ImVec2(std::max(rest.x, 1.0f), std::max(rest.y, 24.0f)));
    if (ImGui::IsItemClicked()) commands.select({});
    dropTarget({});
    ImGui::EndChild();
    if (mDropped) commands.reparent(mDragged, mDropParent);
    ImGui::End();
}

} // namespace penumbra
