// SPDX-License-Identifier: MIT
#include "app/EditorOptions.h"

#include "app/EditorCommands.h"

#include <imgui.h>

#include <string>

namespace penumbra {

bool EditorOptions::parameterWidget(const Param& p) {
    const char* label = p.key.c_str();
    bool changed = false;
    switch (p.type) {
    case ParamType::Float: {
        float* target = static_cast<float*>(p.target);
        float shown = *target * p.scale;
        changed = ImGui::SliderFloat(label, &shown, p.minValue, p.maxValue);
        if (changed) *target = shown / p.scale;
        break;
    }
    case ParamType::Int:
        changed = ImGui::SliderInt(label, static_cast<int*>(p.target), int(p.minValue), int(p.maxValue));
        break;
    case ParamType::Bool: changed = ImGui::Checkbox(label, static_cast<bool*>(p.target)); break;
    case ParamType::Enum: {
        int* v = static_cast<int*>(p.target);
        const char* preview = (*v >= 0 && size_t(*v) < p.enumNames.size()) ? p.enumNames[size_t(*v)].c_str() : "?";
        if (ImGui::BeginCombo(label, preview)) {
            for (size_t i = 0; i < p.enumNames.size(); ++i)
                if (ImGui::Selectable(p.enumNames[i].c_str(), *v == int(i))) {
                    *v = int(i);
                    changed = true;
                }
            ImGui::EndCombo();
        }
        break;
    }
    case ParamType::Color:
        changed = ImGui::ColorEdit3(label, &static_cast<glm::vec3*>(p.target)->x,
                                    ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        break;
    }
    if (!p.description.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
    return changed;
}

void EditorOptions::draw(const EditorRect& rect, EditorCommands& commands) {
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    ImGui::Begin("Rendering options", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    ImGui::PushItemWidth(-150.0f);
    std::string_view group;
    bool open = false;
    for (const Param& p : mRegistry.params()) {
        const std::string_view prefix = std::string_view(p.key).substr(0, p.key.find('.'));
        if (prefix != group) {
            group = prefix;
            open = ImGui::CollapsingHeader(std::string(group).c_str(), ImGuiTreeNodeFlags_DefaultOpen);
        }
        if (open && parameterWidget(p)) {
            mRegistry.touch();
            commands.markDirty();
        }
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

} // namespace penumbra
