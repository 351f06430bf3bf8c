// SPDX-License-Identifier: MIT
// exposure: automatic exposure after a step from a dark (0.5 cd/m^2) to a bright (5000 cd/m^2)
// image, 13.3 EV, at 30 frames a second: the time until the exposure is within 0.05 EV of the
// bright image's target, until it has settled on it exactly, the overshoot past it, and the
// flicker (largest frame-to-frame change) over the 30 static frames after settling; plus the post chain's cost on the bright image, with the
// histogram passes (exposure.auto on) and without (off, the baseline).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/PhysicalCamera.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr double kFrameTime = 1.0 / 30.0;
constexpr int kMaxFrames = 600; // 20 s
constexpr int kStaticFrames = 30;
constexpr float kConverged = 0.05f; // EV

ImageF uniformImage(uint32_t w, uint32_t h, float nits) {
    ImageF img;
    img.width = w;
    img.height = h;
    img.rgba.assign(size_t(w) * h * 4, nits / kNitsPerUnit);
    return img;
}

class ExposureExperiment final : public Experiment {
public:
    std::string name() const override { return "exposure"; }
    std::string description() const override {
        return "auto exposure: convergence time, overshoot and flicker after a dark-to-bright step; the post chain's cost";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        if (quick) return {{{"exposure.auto", "false"}}, {{"exposure.auto", "true"}, {"exposure.speedUp", "3"}}};
        return {{{"exposure.auto", "false"}},
                {{"exposure.auto", "true"}, {"exposure.speedUp", "1"}},
                {{"exposure.auto", "true"}, {"exposure.speedUp", "3"}},
                {{"exposure.auto", "true"}, {"exposure.speedUp", "10"}},
                {{"exposure.auto", "true"}, {"exposure.speedUp", "3"}, {"exposure.lowPercent", "50"},
                 {"exposure.highPercent", "98"}}};
    }
    Status setUp(BenchContext& c) override {
        mCamera = c.scene().createEntity("camera");
        c.scene().add(mCamera, Transform{.position = {0, 0, 1}});
        c.scene().add(mCamera, Camera{.verticalFovRad = glm::radians(60.0f)});
        mDark = uniformImage(c.width(), c.height(), 0.5f);
        mBright = uniformImage(c.width(), c.height(), 5000.0f);
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        c.settings().sky.enabled = false;
        c.settings().shadow.enabled = false;
        RenderContext& r = c.render();
        r.setHdrOverride(mBright);
        c.measure(mCamera, row, {});
        if (!c.settings().exposure.enabled) {
            row.metrics = {{"speed_up", 0.0}, {"convergence_s", 0.0}, {"settled_s", 0.0}, {"overshoot_ev", 0.0},
                           {"flicker_ev", 0.0}};
            r.setHdrOverride({});
            return {};
        }
        double t = 1000.0; // after measure()'s frames, a long gap: the first step counts as 1/60 s
        auto step = [&] {
            t += kFrameTime;
            r.renderFrame(c.view(mCamera, t), c.settings(), {});
            return r.exposureReadout();
        };
        // Settled in the dark: switching auto exposure off and on jumps to the frame's target.
        r.setHdrOverride(mDark);
        c.settings().exposure.enabled = false;
        step();
        c.settings().exposure.enabled = true;
        step();
        r.setHdrOverride(mBright);
        double overshoot = 0.0, flicker = 0.0, converged = -1.0, settled = -1.0;
        float previous = 0.0f;
        int still = 0;
        for (int k = 1; k <= kMaxFrames && still < kStaticFrames; ++k) {
            const ExposureReadout e = step();
            overshoot = std::max(overshoot, double(e.ev100 - e.targetEv100));
            if (converged < 0.0 && std::abs(e.ev100 - e.targetEv100) <= kConverged) converged = k * kFrameTime;
            if (settled >= 0.0) {
                flicker = std::max(flicker, double(std::abs(e.ev100 - previous)));
                still++;
            } else if (e.ev100 == e.targetEv100) {
                settled = k * kFrameTime;
            }
            previous = e.ev100;
        }
        r.setHdrOverride({});
        row.metrics = {{"speed_up", c.settings().exposure.speedUp},
                       {"convergence_s", converged},
                       {"settled_s", settled},
                       {"overshoot_ev", overshoot},
                       {"flicker_ev", flicker}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        c.render().setHdrOverride({});
        c.scene().destroyEntity(mCamera);
    }
    ChartSpec chart() const override {
        return {.yMetric = "convergence_s", .yLabel = "seconds to within 0.05 EV after a 13.3 EV step",
                .title = "Auto exposure: post-chain cost against convergence time"};
    }

private:
    Entity mCamera;
    ImageF mDark, mBright;
};

} // namespace

std::unique_ptr<Experiment> makeExposureExperiment() { return std::make_unique<ExposureExperiment>(); }

} // namespace penumbra
