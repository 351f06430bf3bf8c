// SPDX-License-Identifier: MIT
// atmosphere: the physical sky's LUT sizes and ray-march steps against the CPU reference
// (src/reference/AtmosphereReference: Simpson single scattering plus Monte Carlo for every higher
// order, converged to ~0.3 %), and the LUTs' cost with every LUT recomputed every frame.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/SkyComparison.h"
#include "penumbra/hierarchy/Components.h"
#include "render/AtmosphereModel.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace penumbra {
namespace {

constexpr float kSunElevationDeg = 10.0f;
constexpr float kCameraAltitude = 2.0f;
constexpr float kPitchDeg = 15.0f;
constexpr float kPi = 3.14159265f;

using Case = std::vector<std::pair<std::string, std::string>>;

class AtmosphereExperiment final : public Experiment {
public:
    std::string name() const override { return "atmosphere"; }
    std::string description() const override {
        return "physical sky: LUT sizes and steps against the CPU reference (sun 10 degrees, camera on the ground)";
    }
    std::vector<Case> cases(bool quick) const override {
        std::vector<Case> out;
        const std::vector<std::pair<int, int>> views =
            quick ? std::vector<std::pair<int, int>>{{48, 27}, {192, 108}}
                  : std::vector<std::pair<int, int>>{{24, 14}, {48, 27}, {96, 54}, {192, 108}, {384, 216}};
        for (auto [w, h] : views)
            out.push_back({{"atmosphere.skyViewWidth", std::to_string(w)}, {"atmosphere.skyViewHeight", std::to_string(h)}});
        for (int steps : quick ? std::vector<int>{4} : std::vector<int>{4, 8, 16, 60})
            out.push_back({{"atmosphere.skyViewSteps", std::to_string(steps)}});
        for (auto [w, h] : quick ? std::vector<std::pair<int, int>>{{32, 8}} : std::vector<std::pair<int, int>>{{32, 8}, {64, 16}})
            out.push_back({{"atmosphere.transmittanceWidth", std::to_string(w)},
                           {"atmosphere.transmittanceHeight", std::to_string(h)}});
        if (!quick) {
            out.push_back({{"atmosphere.multiScatteringSize", "8"}});
            out.push_back({{"atmosphere.fp16", "false"}});
        }
        return out;
    }
    Status setUp(BenchContext& c) override {
        HierarchyContext& s = c.scene();
        const float el = glm::radians(kSunElevationDeg);
        mToSun = glm::vec3(0.0f, std::sin(el), std::cos(el));
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{.rotation = glm::quatLookAt(-mToSun, glm::vec3(0, 1, 0))});
        s.add(mSun, Light{.type = LightType::Directional, .intensity = 1.0f});
        mCamera = s.createEntity("camera");
        const float p = glm::radians(kPitchDeg);
        s.add(mCamera, Transform{.position = {0.0f, kCameraAltitude, 0.0f},
                                 .rotation = glm::quatLookAt(glm::vec3(0.0f, std::sin(p), std::cos(p)), glm::vec3(0, 1, 0))});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(90.0f)});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        RenderSettings& settings = c.settings();
        settings.sky.model = int(SkyModel::Physical);
        settings.shadow.enabled = false;
        settings.atmosphere.alwaysUpdate = true; // time every LUT, every frame
        const SceneView view = c.measure(mCamera, row, {.hdr = true});
        if (!mReference) {
            AtmosphereOptions options;
            options.samples = 1024;
            options.minScatteringOrder = 2;
            auto reference = AtmosphereReference::create(atmosphereParams(AtmosphereSettings{}), options);
            if (!reference) return reference.error();
            const ImageF& hdr = c.render().capturedHdr();
            mSamples = skySamples(view, hdr.width, hdr.height, std::max(1u, std::max(hdr.width, hdr.height) / 24));
            mReference = referenceSky(*reference, kCameraAltitude, glm::dvec3(mToSun), mSamples);
        }
        const SkyError e = compareSky(c.render().capturedHdr(), mSamples, *mReference, kPi);
        row.metrics = {{"psnr_db", e.psnrDb},
                       {"mean_rel_error", e.meanRelative},
                       {"max_rel_error", e.maxRelative},
                       {"colour_error_deg", e.colourDeg},
                       {"sky_ms", row.gpuMedianMs[size_t(PassId::Sky)]},
                       {"samples", double(e.count)}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        c.scene().destroyEntity(mSun);
        c.scene().destroyEntity(mCamera);
    }
    ChartSpec chart() const override {
        return {.xLabel = "LUT passes, GPU ms per frame (every LUT recomputed)",
                .xMetric = "sky_ms",
                .yMetric = "mean_rel_error",
                .yLabel = "mean relative luminance error vs the CPU reference",
                .title = "Physical sky: LUT size and steps against error (sun 10 degrees)",
                .logY = true};
    }

private:
    Entity mSun, mCamera;
    glm::vec3 mToSun{0.0f, 1.0f, 0.0f};
    std::vector<SkySample> mSamples;
    std::optional<std::vector<glm::dvec3>> mReference;
};

} // namespace

std::unique_ptr<Experiment> makeAtmosphereExperiment() { return std::make_unique<AtmosphereExperiment>(); }

} // namespace penumbra
