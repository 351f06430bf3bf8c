// SPDX-License-Identifier: MIT
#pragma once
// What the editor's Reference window asks for and shows (ReferencePreview, EditorReference).
#include <cstdint>
#include <optional>
#include <string>

namespace penumbra {

struct ReferenceProgress {
    uint32_t samples = 0; // per pixel, accumulated so far
    uint32_t target = 0;
    // RMS of the per-pixel standard error of luminance over the pixels that show a surface: the
    // noise left in the estimate (falls as 1 / sqrt(samples)).
    double noiseRms = 0.0;
    double seconds = 0.0; // tracing time so far, Embree's build included
    bool running = false;
    std::string error; // why the trace could not run; empty otherwise
};

// What the Reference window shows in place of the scene.
enum class ReferenceDisplay : uint8_t { Engine, Reference, Error };

// The Reference window's requests for one frame.
struct ReferenceRequest {
    bool start = false; // trace the current view
    bool cancel = false;
    uint32_t samples = 64; // per pixel, for start
    std::optional<ReferenceDisplay> show;
};

struct ReferenceStatus {
    ReferenceProgress progress;
    ReferenceDisplay display = ReferenceDisplay::Engine;
    bool traced = false; // a trace exists (done, under way or cancelled)
    bool stale = false;  // the camera or the image size changed since it started
};

} // namespace penumbra
