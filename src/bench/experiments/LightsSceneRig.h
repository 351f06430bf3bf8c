// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "bench/BenchTypes.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/SceneView.h"

namespace penumbra {

class BenchContext;

// The `lights` demo scene as the light experiments measure it: its own settings on top of each
// case, its camera, its lights placed for the case's lights.count at a fixed time.
class LightsSceneRig {
public:
    Status setUp(BenchContext& c);
    // Measures the current case; the last frame captures the display (and with `hdr` the linear
    // HDR image) and counts lights per pixel. `view`, when set, receives the measured view.
    Status measure(BenchContext& c, BenchRow& row, bool hdr = false, SceneView* view = nullptr);
    void tearDown(BenchContext& c);

private:
    LoadedScene mLoaded;
};

// Largest RGB difference in code values, and the fraction of pixels within 1 of `reference`;
// {-1, 0} when the sizes differ.
struct DisplayDifference {
    int maxDiff = -1;
    double within1 = 0.0;
};
DisplayDifference displayDifference(const Image8& image, const Image8& reference);

} // namespace penumbra
