// SPDX-License-Identifier: MIT
#include "app/EditorReference.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace penumbra {

void EditorReference::draw(const EditorRect& rect, const ReferenceStatus* status, EditorState& state) {
    if (!mOpen) return;
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    if (!ImGui::Begin("Reference", &mOpen, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
        ImGui::End();
        return;
    }
    ReferenceRequest& request = state.requests.reference;
    const ReferenceStatus none;
    const ReferenceStatus& s = status ? *status : none;
    const ReferenceProgress& p = s.progress;
    // A trace started elsewhere (a script) shows its own sample count.
    if (p.target != 0 && p.target != mShownTarget) mSamples = int(p.target);
    mShownTarget = p.target;
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderInt("spp", &mSamples, 4, 1024, "%d", ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    if (ImGui::Button(p.running ? "Restart" : "Trace view")) {
        request.start = true;
        request.samples = uint32_t(std::max(mSamples, 1));
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!p.running);
    if (ImGui::Button("Cancel")) request.cancel = true;
    ImGui::EndDisabled();

    const float fraction = p.target ? float(p.samples) / float(p.target) : 0.0f;
    char label[96];
    std::snprintf(label, sizeof label, "%u / %u spp, %.1f s", p.samples, p.target, p.seconds);
    ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), s.traced ? label : "not traced");
    if (p.samples > 0)
        ImGui::Text("noise (RMS standard error of luminance): %.4g", p.noiseRms);
    else
        ImGui::TextDisabled("noise: no samples yet");

    int shown = int(s.display);
    bool changed = ImGui::RadioButton("Engine", &shown, int(ReferenceDisplay::Engine));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("Reference", &shown, int(ReferenceDisplay::Reference));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("Error", &shown, int(ReferenceDisplay::Error));
    if (changed) request.show = ReferenceDisplay(shown);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("|engine - reference| / reference in luminance: black 0, blue, red, yellow, white >= 50 %%");
    if (!p.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", p.error.c_str());
    else if (s.stale) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "the view changed since the trace: trace again");
    ImGui::End();
}

} // namespace penumbra
