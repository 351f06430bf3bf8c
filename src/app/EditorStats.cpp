// SPDX-License-Identifier: MIT
#include "app/EditorStats.h"

#include "app/EditorUi.h"

#include <imgui.h>

#include <algorithm>

namespace penumbra {

void EditorStats::draw(const EditorRect& rect, const UiFrameInput& in, double uiMs) {
    mCpu[size_t(mHead)] = float(in.cpuMs);
    for (size_t p = 0; p < mGpu.size(); ++p)
        mGpu[p][size_t(mHead)] = in.stats && in.stats->gpuMs[p] > 0 ? float(in.stats->gpuMs[p]) : 0.0f;
    mHead = (mHead + 1) % kHistory;
    mCount = std::min(mCount + 1, kHistory);
    // Oldest first: with a full buffer that is the slot about to be overwritten.
    const int offset = mCount == kHistory ? mHead : 0;

    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted(in.deviceName.c_str());
    ImGui::Text("%.1f fps   CPU %.2f ms   UI %.2f ms", in.fps, in.cpuMs, uiMs);
    const float plotWidth = ImGui::GetContentRegionAvail().x;
    const float cpuMax = std::max(16.7f, *std::max_element(mCpu.begin(), mCpu.end()));
    ImGui::PlotLines("##cpu", mCpu.data(), mCount, offset, "CPU ms", 0.0f, cpuMax, ImVec2(plotWidth, 36));
    if (in.stats) {
        float gpuMax = 1.0f;
        for (const auto& pass : mGpu) gpuMax = std::max(gpuMax, *std::max_element(pass.begin(), pass.end()));
        for (size_t p = 0; p < mGpu.size(); ++p) {
            const double ms = in.stats->gpuMs[p];
            if (ms >= 0) ImGui::Text("GPU %-7s %7.3f ms", passName(PassId(p)), ms);
            else ImGui::Text("GPU %-7s  skipped", passName(PassId(p)));
            ImGui::SameLine(170.0f);
            ImGui::PushID(int(p));
            ImGui::PlotLines("##gpu", mGpu[p].data(), mCount, offset, nullptr, 0.0f, gpuMax,
                             ImVec2(std::max(20.0f, plotWidth - 162.0f), ImGui::GetTextLineHeight()));
            ImGui::PopID();
        }
        ImGui::Text("GPU total   %7.3f ms", in.stats->gpuTotalMs);
        const RenderStats& st = *in.stats;
        // Items (entities) drawn, the draw calls they took, and those culled before the pass.
        for (PassId p : {PassId::Shadow, PassId::Prepass, PassId::Scene}) {
            const PassDraws& d = st.passDraws[size_t(p)];
            if (p == PassId::Shadow && d.items == 0 && d.calls == 0 && d.culled == 0) {
                ImGui::Text("draws %-7s  map not re-rendered", passName(p));
                continue;
            }
            if (p == PassId::Prepass && d.calls == 0 && d.items == 0) continue;
            ImGui::Text("draws %-7s %6u in %5u calls, %6u culled", passName(p), d.items, d.calls, d.culled);
        }
        ImGui::Text("lights %u via %s", st.lightCount, lightPipelineName(st.lightPipeline));
        if (st.lightListCapacity > 0)
            ImGui::Text("  lists: %u per cell, max %u, %u overflowed", st.lightListCapacity, st.lightMaxPerCell,
                        st.lightOverflowCells);
        ImGui::Text("device memory %.1f / %.1f MiB", in.stats->deviceMemoryUsed / 1048576.0,
                    in.stats->deviceMemoryReserved / 1048576.0);
    }
    ImGui::End();
}

} // namespace penumbra
