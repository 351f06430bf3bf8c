// SPDX-License-Identifier: MIT
#include "app/EditorConsole.h"

#include <imgui.h>

#include <string>

namespace penumbra {

void EditorConsole::refresh() {
    uint64_t total = 0;
    for (LogLevel level : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error})
        total += mLog.count(level);
    if (total != mSeen) {
        mSeen = total;
        mEntries = mLog.entries();
        mShownStale = true;
    }
    if (!mShownStale && mShownLevel == mLevel && mShownFilter == mFilter) return;
    mShownStale = false;
    mShownLevel = mLevel;
    mShownFilter = mFilter;
    mShown.clear();
    for (size_t i = 0; i < mEntries.size(); ++i) {
        const LogEntry& e = mEntries[i];
        if (int(e.level) < mLevel) continue;
        if (!mShownFilter.empty() && e.message.find(mShownFilter) == std::string::npos &&
            e.source.find(mShownFilter) == std::string::npos)
            continue;
        mShown.push_back(uint32_t(i));
    }
}

void EditorConsole::draw(const EditorRect& rect) {
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    ImGui::Begin("Console", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    const char* levels[] = {"debug", "info", "warning", "error"};
    ImGui::SetNextItemWidth(100);
    ImGui::Combo("level", &mLevel, levels, 4);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(200);
    ImGui::InputText("filter", mFilter, sizeof(mFilter));
    ImGui::SameLine();
    refresh();
    ImGui::TextDisabled("%zu of %zu", mShown.size(), mEntries.size());
    ImGui::BeginChild("log");
    const bool follow = ImGui::GetScrollY() >= ImGui::GetScrollMaxY();
    ImGuiListClipper clipper;
    clipper.Begin(int(mShown.size()));
    while (clipper.Step()) {
        for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
            const LogEntry& e = mEntries[mShown[size_t(row)]];
            const ImVec4 colour = e.level == LogLevel::Error     ? ImVec4(1, 0.4f, 0.4f, 1)
                                  : e.level == LogLevel::Warning ? ImVec4(1, 0.85f, 0.3f, 1)
                                  : e.level == LogLevel::Debug   ? ImVec4(0.6f, 0.6f, 0.6f, 1)
                                                                 : ImVec4(0.85f, 0.85f, 0.85f, 1);
            ImGui::TextColored(colour, "[%s] %s: %s", logLevelName(e.level), e.source.c_str(), e.message.c_str());
        }
    }
    if (follow) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
    ImGui::End();
}

} // namespace penumbra
