// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "app/ReferenceRequest.h"

#include <cstdint>

namespace penumbra {

// The "Reference" window (View > Reference): traces the current view with the path tracer in the
// background (ReferencePreview does the work), shows its progress in samples per pixel and the
// noise left, and flips the viewport between the engine's image, the reference and the error map.
class EditorReference {
public:
    void draw(const EditorRect& rect, const ReferenceStatus* status, EditorState& state);
    bool& open() { return mOpen; }

private:
    bool mOpen = false;
    int mSamples = 64;
    uint32_t mShownTarget = 0; // the trace target the slider last followed
};

} // namespace penumbra
