// SPDX-License-Identifier: MIT
#include "app/EditorUi.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/window/Window.h"

#include <imgui.h>

#include <cstdio>
#include <cstring>

namespace penumbra {

EditorUi::EditorUi(Log& log, ParameterRegistry& registry, Window* window)
    : mLog(log), mRegistry(registry), mWindow(window) {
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

std::string EditorUi::takeSaveRequest() {
    std::string s = std::move(mSaveRequest);
    mSaveRequest.clear();
    return s;
}

std::string EditorUi::takeSceneRequest() {
    std::string s = std::move(mSceneRequest);
    mSceneRequest.clear();
    return s;
}

void EditorUi::build(float dt, uint32_t width, uint32_t height, const UiFrameInput& in, HierarchyContext& scene) {
    ImGuiIO& io = ImGui::GetIO();
    if (mWindow) {
        mWindow->newImGuiFrame();
    } else {
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
    }
    ImGui::NewFrame();
    if (mVisible) {
        statsWindow(in);
        optionsWindow(in);
        hierarchyWindow(scene);
        consoleWindow();
    }
    ImGui::Render();
}

void EditorUi::statsWindow(const UiFrameInput& in) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_Always);
    ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    ImGui::Text("%s", in.deviceName.c_str());
    ImGui::Text("%.1f fps   CPU %.2f ms", in.fps, in.cpuMs);
    mFrameTimes.push_back(float(in.cpuMs));
    if (mFrameTimes.size() > 120) mFrameTimes.pop_front();
    std::vector<float> times(mFrameTimes.begin(), mFrameTimes.end());
    ImGui::PlotLines("##frametimes", times.data(), int(times.size()), 0, "CPU ms", 0.0f, 50.0f, ImVec2(280, 40));
    if (in.stats) {
        for (size_t i = 0; i < in.stats->gpuMs.size(); ++i) {
            const double ms = in.stats->gpuMs[i];
            if (ms >= 0) ImGui::Text("GPU %-8s %7.3f ms", passName(PassId(i)), ms);
            else ImGui::Text("GPU %-8s  skipped", passName(PassId(i)));
        }
        ImGui::Text("GPU total    %7.3f ms", in.stats->gpuTotalMs);
        ImGui::Text("device memory %.1f MiB used / %.1f MiB reserved", in.stats->deviceMemoryUsed / 1048576.0,
                    in.stats->deviceMemoryReserved / 1048576.0);
    }
    ImGui::End();
}

bool EditorUi::parameterWidget(const Param& p) {
    const char* label = p.key.c_str();
    bool changed = false;
    switch (p.type) {
    case ParamType::Float:
        changed = ImGui::SliderFloat(label, static_cast<float*>(p.target), p.minValue, p.maxValue);
        break;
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

void EditorUi::optionsWindow(const UiFrameInput& in) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x - 370, 10), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(360, size.y * 0.6f), ImGuiCond_Always);
    ImGui::Begin("Rendering options", nullptr, ImGuiWindowFlags_NoMove);
    if (ImGui::BeginCombo("scene", in.currentScene.c_str())) {
        for (const auto& s : in.scenes)
            if (ImGui::Selectable(s.c_str(), s == in.currentScene)) mSceneRequest = s;
        ImGui::EndCombo();
    }
    if (in.scenePath != mLastScenePath) {
        mLastScenePath = in.scenePath;
        std::snprintf(mSavePath, sizeof(mSavePath), "%s", in.scenePath.c_str());
    }
    ImGui::InputText("file", mSavePath, sizeof(mSavePath));
    ImGui::SameLine();
    if (ImGui::Button("Save") && mSavePath[0]) mSaveRequest = mSavePath;
    if (!mStatus.empty()) ImGui::TextWrapped("%s", mStatus.c_str());
    std::string group;
    bool open = false;
    for (const Param& p : mRegistry.params()) {
        const std::string prefix = p.key.substr(0, p.key.find('.'));
        if (prefix != group) {
            group = prefix;
            open = ImGui::CollapsingHeader(group.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
        }
        if (open && parameterWidget(p)) mRegistry.touch();
    }
    ImGui::End();
}

void EditorUi::hierarchyNode(HierarchyContext& scene, Entity e) {
    const std::string_view name = scene.name(e);
    const std::string label = (name.empty() ? std::string("entity") : std::string(name)) + "##" + std::to_string(e.bits);
    const auto children = scene.children(e);
    const ImGuiTreeNodeFlags flags = children.empty() ? ImGuiTreeNodeFlags_Leaf : ImGuiTreeNodeFlags_None;
    if (ImGui::TreeNodeEx(label.c_str(), flags)) {
        if (const Transform* t = scene.get<Transform>(e))
            ImGui::TextDisabled("pos %.2f %.2f %.2f", t->position.x, t->position.y, t->position.z);
        for (Entity c : children) hierarchyNode(scene, c);
        ImGui::TreePop();
    }
}

void EditorUi::hierarchyWindow(HierarchyContext& scene) {
    ImGui::SetNextWindowPos(ImVec2(10, 260), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(300, 260), ImGuiCond_Always);
    ImGui::Begin("Hierarchy", nullptr, ImGuiWindowFlags_NoMove);
    ImGui::Text("%zu entities", scene.entityCount());
    for (Entity e : scene.roots()) hierarchyNode(scene, e);
    ImGui::End();
}

void EditorUi::consoleWindow() {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(320, size.y - 190), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(size.x - 700 > 300 ? size.x - 700 : 300, 180), ImGuiCond_Always);
    ImGui::Begin("Console", nullptr, ImGuiWindowFlags_NoMove);
    const char* levels[] = {"debug", "info", "warning", "error"};
    ImGui::SetNextItemWidth(100);
    ImGui::Combo("level", &mConsoleLevel, levels, 4);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(200);
    ImGui::InputText("filter", mConsoleFilter, sizeof(mConsoleFilter));
    ImGui::BeginChild("log");
    for (const LogEntry& e : mLog.entries()) {
        if (int(e.level) < mConsoleLevel) continue;
        if (mConsoleFilter[0] && e.message.find(mConsoleFilter) == std::string::npos &&
            e.source.find(mConsoleFilter) == std::string::npos)
            continue;
        const ImVec4 colour = e.level == LogLevel::Error     ? ImVec4(1, 0.4f, 0.4f, 1)
                              : e.level == LogLevel::Warning ? ImVec4(1, 0.85f, 0.3f, 1)
                                                             : ImVec4(0.85f, 0.85f, 0.85f, 1);
        ImGui::TextColored(colour, "[%s] %s: %s", logLevelName(e.level), e.source.c_str(), e.message.c_str());
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
    ImGui::End();
}

} // namespace penumbra
