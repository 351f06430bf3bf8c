// SPDX-License-Identifier: MIT
// shadow-bias: constant x slope-scaled x normal-offset bias at sun elevations 5..90 degrees ->
// acne rate (ground the analytic reference says is lit but the shadow map darkens) against the
// peter-panning gap (how far from a box's footprint its GPU shadow starts: the distance of the
// nearest ground point that both the reference and the GPU shadow).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/experiments/AnalyticScene.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace penumbra {
namespace {

constexpr float kBoxHalf = 1.0f;
constexpr float kSunAzimuthDeg = 30.0f;
// A shadow that starts further than this from the footprint counts as fully detached.
constexpr float kContactZone = 1.5f;

class ShadowBiasExperiment final : public Experiment {
public:
    std::string name() const override { return "shadow-bias"; }
    std::string description() const override {
        return "constant x slope x normal-offset bias at sun elevations 5..90: acne rate vs peter-panning gap";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        const std::vector<std::string> elevations = quick ? std::vector<std::string>{"10", "45"}
                                                          : std::vector<std::string>{"5", "15", "30", "60", "90"};
        const std::vector<std::string> constants = quick ? std::vector<std::string>{"0", "2"} : std::vector<std::string>{"0", "1", "4"};
        const std::vector<std::string> slopes = quick ? std::vector<std::string>{"1.5"} : std::vector<std::string>{"0", "1.5", "4"};
        const std::vector<std::string> normals = quick ? std::vector<std::string>{"0.75"} : std::vector<std::string>{"0", "0.75", "2"};
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const auto& e : elevations)
            for (const auto& cb : constants)
                for (const auto& sb : slopes)
                    for (const auto& nb : normals)
                        out.push_back({{"sun.elevation", e}, {"shadow.constantBias", cb}, {"shadow.slopeBias", sb},
                                       {"shadow.normalOffset", nb}, {"shadow.filter", "hard"}, {"shadow.cache", "false"},
                                       {"debug.view", "shadow"}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto plane = c.render().createMesh(makePlane(40.0f, 40.0f, 1), "bench.ground");
        auto cube = c.render().createMesh(makeCube(2.0f * kBoxHalf), "bench.box");
        if (!plane) return plane.error();
        if (!cube) return cube.error();
        mPlane = *plane;
        mCube = *cube;
        MaterialDesc d;
        auto m = c.render().createMaterial(d);
        if (!m) return m.error();
        mMaterial = *m;
        HierarchyContext& s = c.scene();
        mGround = s.createEntity("ground");
        s.add(mGround, Transform{});
        s.add(mGround, Render{.mesh = mPlane, .material = mMaterial});
        mBox = s.createEntity("box");
        s.add(mBox, Transform{.position = {0, kBoxHalf, 0}});
        s.add(mBox, Render{.mesh = mCube, .material = mMaterial});
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{});
        s.add(mSun, Light{.type = LightType::Directional, .intensity = 1.0f});
        mCamera = s.createEntity("camera");
        const glm::vec3 eye{-5.0f, 6.0f, -9.0f};
        s.add(mCamera, Transform{.position = eye, .rotation = glm::quatLookAt(glm::normalize(glm::vec3(-1, 0, -2) - eye), glm::vec3(0, 1, 0))});
        s.add(mCamera, Camera{});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const float az = glm::radians(kSunAzimuthDeg), el = glm::radians(c.settings().sun.elevationDeg);
        const glm::vec3 toSun{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
        const glm::vec3 up = std::abs(toSun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        c.scene().get<Transform>(mSun)->rotation = glm::quatLookAt(-toSun, up);
        const SceneView view = c.measure(mCamera, row, {.hdr = true});
        const ImageF& hdr = c.render().capturedHdr();
        const glm::mat4 inv = glm::inverse(view.proj * view.view);
        const glm::vec3 boxMin{-kBoxHalf, 0.0f, -kBoxHalf}, boxMax{kBoxHalf, 2.0f * kBoxHalf, kBoxHalf};
        uint64_t lit = 0, acne = 0, visibleShadow = 0;
        double gap = kContactZone;
        for (uint32_t y = 0; y < hdr.height; ++y)
            for (uint32_t x = 0; x < hdr.width; ++x) {
                const BenchRay ray = pixelRay(inv, x, y, hdr.width, hdr.height);
                const auto tg = hitGround(ray);
                if (!tg) continue;
                const auto tb = hitBox(ray, boxMin, boxMax);
                if (tb && *tb < *tg) continue;
                const glm::vec3 p = ray.origin + *tg * ray.direction;
                if (std::abs(p.x) > 19.0f || std::abs(p.z) > 19.0f) continue;
                const bool shadowed = hitBox({p + glm::vec3(0, 1e-4f, 0), toSun}, boxMin, boxMax).has_value();
                const bool gpuLit = hdr.at(x, y).r >= 0.5f;
                if (!shadowed) {
                    lit++;
                    acne += gpuLit ? 0 : 1;
                } else {
                    visibleShadow++;
                    if (!gpuLit) {
                        const float dx = std::max(std::abs(p.x) - kBoxHalf, 0.0f), dz = std::max(std::abs(p.z) - kBoxHalf, 0.0f);
                        gap = std::min(gap, double(std::sqrt(dx * dx + dz * dz)));
                    }
                }
            }
        // An overhead sun hides the whole shadow under the box: nothing to measure, no gap.
        if (visibleShadow == 0) gap = 0.0;
        row.metrics = {{"acne_rate", lit ? double(acne) / double(lit) : 0.0}, {"peter_panning_gap_m", gap}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (Entity e : {mGround, mBox, mSun, mCamera}) c.scene().destroyEntity(e);
        c.render().destroy(mMaterial);
        c.render().destroy(mPlane);
        c.render().destroy(mCube);
    }
    ChartSpec chart() const override {
        return {.xLabel = "peter-panning gap (m)", .xMetric = "peter_panning_gap_m", .yMetric = "acne_rate", .yLabel = "acne rate (false shadow on lit ground)",
                .title = "Shadow bias: acne against peter-panning"};
    }

private:
    MeshHandle mPlane, mCube;
    MaterialHandle mMaterial;
    Entity mGround, mBox, mSun, mCamera;
};

} // namespace

std::unique_ptr<Experiment> makeShadowBiasExperiment() { return std::make_unique<ShadowBiasExperiment>(); }

} // namespace penumbra
