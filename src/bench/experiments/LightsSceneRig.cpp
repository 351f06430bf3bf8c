// SPDX-License-Identifier: MIT
#include "bench/experiments/LightsSceneRig.h"

#include "app/CameraController.h"
#include "bench/BenchContext.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"

#include <cstdlib>

namespace penumbra {
namespace {
constexpr double kTime = 2.0;
} // namespace

Status LightsSceneRig::setUp(BenchContext& c) {
    auto loaded = buildDemoScene("lights", c.scene(), c.render());
    if (!loaded) return loaded.error();
    mLoaded = std::move(*loaded);
    return {};
}

Status LightsSceneRig::measure(BenchContext& c, BenchRow& row, bool hdr, SceneView* view) {
    for (const auto& [k, v] : mLoaded.settings)
        if (Status s = c.set(k, v); !s) return s;
    CameraController camera;
    camera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
    camera.apply(*c.scene().get<Transform>(mLoaded.camera));
    mLoaded.update(c.scene(), c.settings(), kTime);
    const SceneView measured = c.measure(mLoaded.camera, row, {.display = true, .hdr = hdr, .countLights = true}, kTime);
    if (view) *view = measured;
    return {};
}

void LightsSceneRig::tearDown(BenchContext& c) { releaseScene(mLoaded, c.scene(), c.render()); }

DisplayDifference displayDifference(const Image8& image, const Image8& reference) {
    DisplayDifference d;
    if (image.rgba.size() != reference.rgba.size() || image.rgba.empty()) return d;
    uint64_t within = 0;
    d.maxDiff = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        int worst = 0;
        for (size_t k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(image.rgba[i + k]) - int(reference.rgba[i + k])));
        d.maxDiff = std::max(d.maxDiff, worst);
        within += worst <= 1;
    }
    d.within1 = double(within) / double(image.rgba.size() / 4);
    return d;
}

} // namespace penumbra
