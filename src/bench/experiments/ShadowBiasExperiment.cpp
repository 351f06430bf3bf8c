// SPDX-License-Identifier: MIT
// shadow-bias: constant x slope-scaled x normal-offset bias at sun elevations 5..90 degrees ->
// acne rate (ground the analytic reference says is lit but the shadow map darkens) against the
// peter-panning gap: how far from a thin slab's edge its GPU shadow starts, measured along the
// shadow's direction in a close-up of the contact edge (0.6 m over the image height, so a pixel
// is under a millimetre at 720 rows) where the reference's shadow starts at the edge. Each is
// scored twice: against the analytic hard sun (acne_rate, peter_panning_gap_m) and against the
// sun as it is, a disc of sun.angularDiameter (the path tracer's visible share of the disc:
// disc_acne_rate where it is >= 0.5, disc_soft_rmse of the shadow factor against it over the
// ground, disc_gap_m from where its share first falls under 0.5), with the share's own
// binomial noise and whether it meets the noise rule (noise_ok).
#include "bench/AdaptiveTruth.h"
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/experiments/AnalyticScene.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "reference/PathTracer.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace penumbra {
namespace {

constexpr float kBoxHalf = 1.0f;
// A 2 x 2 m slab 5 cm thick on the ground beside the box: the surface that shadows the ground at
// its edge is 5 cm above it, so depth bias can detach the shadow (the box's top face, 2 m up,
// never lets it: its contact gap is 0 at any bias).
constexpr glm::vec3 kSlabMin{4.0f, 0.0f, -1.0f}, kSlabMax{6.0f, 0.05f, 1.0f};
constexpr float kSunAzimuthDeg = 30.0f;
// The close-up: a camera this high straight over the middle of the footprint's -Z edge, the
// edge the shadow leaves from at azimuth 30 degrees, seeing kCloseUpSpan metres top to bottom.
constexpr float kCloseUpHeight = 3.0f;
constexpr float kCloseUpSpan = 0.6f;
// Rays over the sun's disc per pixel (binomial noise at most 0.5/sqrt(n) in a penumbra).
constexpr uint32_t kDiscSamples = 256, kDiscSamplesQuick = 64;

// The disc sun's visible share per pixel from the main camera and from the close-up.
struct DiscTruth {
    ImageF view, closeUp;
};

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
        mCloseUp = s.createEntity("contact close-up");
        mSlab = s.createEntity("slab");
        s.add(mSlab, Transform{.position = 0.5f * (kSlabMin + kSlabMax), .scale = 0.5f * (kSlabMax - kSlabMin) / kBoxHalf});
        s.add(mSlab, Render{.mesh = mCube, .material = mMaterial});
        s.add(mCloseUp, Transform{.position = {0.5f * (kSlabMin.x + kSlabMax.x), kCloseUpHeight, kSlabMin.z - 0.25f * kCloseUpSpan},
                                  .rotation = glm::quatLookAt(glm::vec3(0, -1, 0), glm::vec3(0, 0, -1))});
        s.add(mCloseUp, Camera{.verticalFovRad = 2.0f * std::atan(0.5f * kCloseUpSpan / kCloseUpHeight)});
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
        const DiscTruth& disc = discTruth(c, view, toSun);
        if (disc.view.width != hdr.width || disc.view.height != hdr.height)
            return Error{"shadow-bias: the disc sun's reference could not be traced"};
        const double n = double(c.options().quick ? kDiscSamplesQuick : kDiscSamples);
        uint64_t lit = 0, acne = 0, ground = 0, discLit = 0, discAcne = 0;
        double softSquared = 0.0, noiseSquared = 0.0;
        for (uint32_t y = 0; y < hdr.height; ++y)
            for (uint32_t x = 0; x < hdr.width; ++x) {
                const BenchRay ray = pixelRay(inv, x, y, hdr.width, hdr.height);
                const auto tg = hitGround(ray);
                if (!tg) continue;
                const auto tb = hitBox(ray, boxMin, boxMax);
                if (tb && *tb < *tg) continue;
                const auto ts = hitBox(ray, kSlabMin, kSlabMax);
                if (ts && *ts < *tg) continue;
                const glm::vec3 p = ray.origin + *tg * ray.direction;
                if (std::abs(p.x) > 19.0f || std::abs(p.z) > 19.0f) continue;
                const BenchRay toLight{p + glm::vec3(0, 1e-4f, 0), toSun};
                const bool shadowed = hitBox(toLight, boxMin, boxMax).has_value() || hitBox(toLight, kSlabMin, kSlabMax).has_value();
                const bool gpuLit = hdr.at(x, y).r >= 0.5f;
                if (!shadowed) {
                    lit++;
                    acne += gpuLit ? 0 : 1;
                }
                const double v = disc.view.at(x, y).r;
                ++ground;
                softSquared += (double(hdr.at(x, y).r) - v) * (double(hdr.at(x, y).r) - v);
                noiseSquared += v * (1.0 - v) / n;
                if (v >= 0.5) {
                    discLit++;
                    discAcne += gpuLit ? 0 : 1;
                }
            }
        const Gaps gaps = contactGap(c, toSun, disc.closeUp);
        const double softRmse = ground ? std::sqrt(softSquared / double(ground)) : 0.0;
        const double noise = ground ? std::sqrt(noiseSquared / double(ground)) : 0.0;
        row.metrics = {{"acne_rate", lit ? double(acne) / double(lit) : 0.0},
                       {"peter_panning_gap_m", gaps.hard},
                       {"disc_acne_rate", discLit ? double(discAcne) / double(discLit) : 0.0},
                       {"disc_soft_rmse", softRmse},
                       {"disc_gap_m", gaps.disc},
                       {"disc_noise_rms", noise},
                       {"noise_ok", noise < kNoiseRule * softRmse ? 1.0 : 0.0}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (Entity e : {mGround, mBox, mSlab, mSun, mCamera, mCloseUp}) c.scene().destroyEntity(e);
        c.render().destroy(mMaterial);
        c.render().destroy(mPlane);
        c.render().destroy(mCube);
        mDisc.clear();
    }
    ChartSpec chart() const override {
        return {.xLabel = "peter-panning gap (m)", .xMetric = "peter_panning_gap_m", .yMetric = "acne_rate", .yLabel = "acne rate (false shadow on lit ground)",
                .title = "Shadow bias: acne against peter-panning"};
    }

private:
    struct Gaps {
        double hard = 0.0, disc = 0.0;
    };

    // The disc sun's share per pixel for this sun (traced once per elevation: the bias does not
    // change it). Precondition: the scene's world matrices are those `view` was made with.
    const DiscTruth& discTruth(BenchContext& c, const SceneView& view, glm::vec3 toSun) {
        const float key = c.settings().sun.elevationDeg;
        if (auto it = mDisc.find(key); it != mDisc.end()) return it->second;
        ReferenceScene scene;
        for (Entity e : {mGround, mBox, mSlab}) {
            scene.meshes.push_back({.mesh = e == mGround ? makePlane(40.0f, 40.0f, 1) : makeCube(2.0f * kBoxHalf),
                                    .world = c.scene().get<Transform>(e)->world});
        }
        scene.sun = {.toSun = toSun, .angularDiameterDeg = c.settings().sun.angularDiameterDeg};
        const uint32_t samples = c.options().quick ? kDiscSamplesQuick : kDiscSamples;
        DiscTruth out;
        const SceneView closeUp = c.view(mCloseUp, 0.0);
        for (const SceneView* v : {&view, &closeUp}) {
            scene.view = v->view;
            scene.proj = v->proj;
            auto tracer = PathTracer::create(scene);
            if (!tracer) continue; // an empty image scores as no visibility
            (v == &view ? out.view : out.closeUp) = (*tracer)->sunVisibility({.width = c.width(), .height = c.height()}, samples);
        }
        return mDisc.emplace(key, std::move(out)).first->second;
    }

    // Median over the close-up's image columns of the distance, along the shadow's direction on
    // the ground, from the slab's -Z edge to the first ground pixel the GPU shadows; the
    // reference's shadow starts at the edge itself. 0 when the sun hides the shadow under the
    // slab; the close-up's reach (~kCloseUpSpan / 2 along -Z) when the GPU shadows none of it.
    // `disc`: the same from where the disc's visible share first falls under 0.5 (the disc's
    // shadow start) rather than from the edge.
    Gaps contactGap(BenchContext& c, glm::vec3 toSun, const ImageF& disc) {
        const glm::vec2 away = -glm::vec2(toSun.x, toSun.z);
        if (glm::length(away) < 1e-4f || away.y >= 0.0f) return {};
        const float stretch = glm::length(away) / -away.y; // along the shadow per metre along -Z
        const SceneView view = c.view(mCloseUp, 0.0);
        if (!c.render().renderFrame(view, c.settings(), {.hdr = true})) return {};
        const ImageF& hdr = c.render().capturedHdr();
        const glm::mat4 inv = glm::inverse(view.proj * view.view);
        const bool haveDisc = disc.width == hdr.width && disc.height == hdr.height;
        std::vector<double> gaps, discGaps;
        for (uint32_t x = 0; x < hdr.width; ++x) {
            double first = -1.0, reach = 0.0, discFirst = -1.0;
            for (uint32_t y = 0; y < hdr.height; ++y) {
                const BenchRay ray = pixelRay(inv, x, y, hdr.width, hdr.height);
                const auto tg = hitGround(ray);
                if (!tg) continue;
                const glm::vec3 p = ray.origin + *tg * ray.direction;
                if (p.z > kSlabMin.z || p.x < kSlabMin.x || p.x > kSlabMax.x) continue; // under or beside it
                if (hitBox(ray, kSlabMin, kSlabMax)) continue;
                const double distance = double(kSlabMin.z - p.z) * stretch;
                reach = std::max(reach, distance);
                if (hdr.at(x, y).r < 0.5f && (first < 0.0 || distance < first)) first = distance;
                if (haveDisc && disc.at(x, y).r < 0.5f && (discFirst < 0.0 || distance < discFirst)) discFirst = distance;
            }
            if (reach <= 0.0) continue;
            gaps.push_back(first >= 0.0 ? first : reach);
            discGaps.push_back(gaps.back() - (discFirst >= 0.0 ? discFirst : reach));
        }
        auto median = [](std::vector<double>& v) {
            if (v.empty()) return 0.0;
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            return v[v.size() / 2];
        };
        return {.hard = median(gaps), .disc = haveDisc ? median(discGaps) : 0.0};
    }

    MeshHandle mPlane, mCube;
    MaterialHandle mMaterial;
    Entity mGround, mBox, mSlab, mSun, mCamera, mCloseUp;
    std::map<float, DiscTruth> mDisc; // by sun elevation
};

} // namespace

std::unique_ptr<Experiment> makeShadowBiasExperiment() { return std::make_unique<ShadowBiasExperiment>(); }

} // namespace penumbra
