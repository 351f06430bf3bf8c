// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/render/RenderContext.h"

#include <array>
#include <string>

namespace penumbra {

struct UiFrameInput;

// The "Stats" window: device, fps, CPU and UI milliseconds, per-pass GPU milliseconds and memory,
// with the last kHistory frames plotted.
class EditorStats {
public:
    static constexpr int kHistory = 120;

    void draw(const EditorRect& rect, const UiFrameInput& in, double uiMs);

private:
    // Ring buffers; mHead is the slot the next frame writes.
    std::array<float, kHistory> mCpu{};
    std::array<std::array<float, kHistory>, size_t(PassId::Count)> mGpu{};
    int mHead = 0;
    int mCount = 0;
};

} // namespace penumbra
