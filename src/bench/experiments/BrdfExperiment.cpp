// SPDX-License-Identifier: MIT
// brdf: the white furnace on the GPU. A white metal sphere (base colour 1, metallic 1) under a
// uniform white environment and no sun must return exactly what it receives, 1 (the reference
// is analytic); without energy compensation it returns the single-scattering lobe's
// directional albedo, which the CPU reference (MetallicRoughnessLobe, its own quadrature) gives
// pixel by pixel: their difference is the error of the split-sum LUT.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "reference/MetallicRoughness.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace penumbra {
namespace {

constexpr float kDistance = 4.0f;
constexpr float kFovDeg = 40.0f;

class BrdfExperiment final : public Experiment {
public:
    std::string name() const override { return "brdf"; }
    std::string description() const override {
        return "white furnace: a white metal sphere under a uniform white sky, per roughness, with and without energy "
               "compensation, against 1 and the CPU quadrature";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const int steps = quick ? 2 : 10;
        for (const char* compensation : {"true", "false"})
            for (int r = 0; r <= steps; ++r) {
                char value[16];
                std::snprintf(value, sizeof value, "%.2f", double(r) / steps);
                out.push_back({{"material.energyCompensation", compensation}, {"x.roughness", value}});
            }
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto mesh = c.render().createMesh(makeUvSphere(1.0f, 128, 64), "bench.furnace.sphere");
        if (!mesh) return mesh.error();
        mMesh = *mesh;
        HierarchyContext& s = c.scene();
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{});
        s.add(mSun, Light{.type = LightType::Directional, .intensity = 0.0f});
        mCamera = s.createEntity("camera");
        s.add(mCamera, Transform{.position = {0.0f, 0.0f, kDistance}});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(kFovDeg)});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const float roughness = std::stof(c.caseValue("x.roughness", "0.5"));
        RenderSettings& settings = c.settings();
        settings.material.model = int(ShadingModel::Pbr);
        settings.sky.enabled = false;
        settings.shadow.enabled = false;
        settings.sun.intensity = 0.0f;
        settings.sun.ambientColor = glm::vec3(1.0f);
        settings.sun.ambientIntensity = 1.0f;
        settings.ibl.enabled = false; // the uniform sky is the constant ambient light
        settings.post.toneMapper = int(ToneMapper::None);
        MaterialDesc d;
        d.name = "bench.furnace";
        d.baseColor = glm::vec4(1.0f);
        d.metallic = 1.0f;
        d.roughness = roughness;
        auto material = c.render().createMaterial(d);
        if (!material) return material.error();
        const Entity sphere = c.scene().createEntity("sphere");
        c.scene().add(sphere, Transform{});
        c.scene().add(sphere, Render{.mesh = mMesh, .material = *material, .castShadows = false});
        const SceneView view = c.measure(mCamera, row, {.hdr = true});
        c.scene().destroyEntity(sphere);
        c.render().destroy(*material);

        const MetallicRoughnessLobe lobe({.albedo = glm::vec3(1.0f), .model = MaterialModel::MetallicRoughness,
                                          .metallic = 1.0f, .roughness = roughness},
                                         settings.material.energyCompensation);
        const ImageF& hdr = c.render().capturedHdr();
        const glm::mat4 inv = glm::inverse(view.proj * view.view);
        const glm::vec3 eye{0.0f, 0.0f, kDistance};
        double sum = 0.0, expected = 0.0, worst = 0.0, lo = 1e9, hi = 0.0;
        uint64_t n = 0;
        for (uint32_t y = 0; y < hdr.height; ++y)
            for (uint32_t x = 0; x < hdr.width; ++x) {
                const glm::vec2 ndc{(float(x) + 0.5f) / float(hdr.width) * 2.0f - 1.0f,
                                    (float(y) + 0.5f) / float(hdr.height) * 2.0f - 1.0f};
                const glm::vec4 far = inv * glm::vec4(ndc, 1.0f, 1.0f);
                const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
                // Ray against the unit sphere at the origin.
                const float b = glm::dot(eye, dir), disc = b * b - (glm::dot(eye, eye) - 1.0f);
                if (disc <= 0.0f) continue;
                const glm::vec3 normal = glm::normalize(eye + (-b - std::sqrt(disc)) * dir);
                // The tessellated silhouette differs from the true sphere's.
                if (glm::dot(normal, -dir) < 0.1f) continue;
                const double v = hdr.at(x, y).r;
                const double want = lobe.ambient(normal, -dir).r;
                sum += v;
                expected += want;
                worst = std::max(worst, std::abs(v - want));
                lo = std::min(lo, v);
                hi = std::max(hi, v);
                n++;
            }
        if (n == 0) return Error{"brdf: the sphere covers no pixel"};
        row.metrics = {{"roughness", roughness},
                       {"reflected_mean", sum / double(n)},
                       {"reflected_min", lo},
                       {"reflected_max", hi},
                       {"cpu_reference_mean", expected / double(n)},
                       {"max_abs_error_vs_cpu", worst},
                       {"loss", 1.0 - sum / double(n)}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        c.scene().destroyEntity(mSun);
        c.scene().destroyEntity(mCamera);
        c.render().destroy(mMesh);
    }
    ChartSpec chart() const override {
        return {.xLabel = "perceptual roughness",
                .xMetric = "roughness",
                .yMetric = "reflected_mean",
                .yLabel = "mean reflected / received (white furnace)",
                .title = "White furnace: a white metal sphere, with and without energy compensation",
                .seriesKey = "material.energyCompensation"};
    }

private:
    MeshHandle mMesh;
    Entity mSun, mCamera;
};

} // namespace

std::unique_ptr<Experiment> makeBrdfExperiment() { return std::make_unique<BrdfExperiment>(); }

} // namespace penumbra
