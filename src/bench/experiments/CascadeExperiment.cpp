// SPDX-License-Identifier: MIT
// cascades: one shadow map against 2..4 cascades (shadow.cascades) in the `city` (1,600 blocks on
// 2.4 km, a street of 0.2 m posts at the camera): misclassification of the shadow term against
// the CPU ray tracer's hard shadow rays and against the path tracer's disc sun
// (PathTracer::sunVisibility); the effective texel size on screen (the screen pixels one
// shadow-map texel spans at view depths 5, 50 and 500 m; 0 beyond the last cascade); temporal
// shimmer: the mean per-pixel change of the shadow term between frames of a slow pan (2 cm a
// frame) of the cascades' fit with the view held still, so that every pixel keeps its point
// (SceneView::cascadeFitShift); 0 with shadow.cascadeSnap.
#include "app/CityScene.h"
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "reference/ImageMetrics.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceRenderer.h"
#include "render/ShadowCascades.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace penumbra {
namespace {

constexpr float kSunElevationDeg = 35.0f;
constexpr float kSunAzimuthDeg = 110.0f;
constexpr float kLitThreshold = 0.5f;
constexpr uint32_t kDiscSamples = 64;
constexpr int kPanFrames = 6;
constexpr float kPanStep = 0.02f; // metres a frame: 1.2 m/s at 60 Hz

class CascadeExperiment final : public Experiment {
public:
    std::string name() const override { return "cascades"; }
    std::string description() const override {
        return "one shadow map vs 2..4 cascades in the city: misclassification (hard and disc sun), texels per pixel, "
               "shimmer with and without snapping, vs ms";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const std::vector<std::string> counts = quick ? std::vector<std::string>{"1", "4"}
                                                      : std::vector<std::string>{"1", "2", "3", "4"};
        const std::vector<std::string> resolutions = quick ? std::vector<std::string>{"1024"}
                                                           : std::vector<std::string>{"1024", "2048"};
        for (const auto& r : resolutions)
            for (const auto& n : counts)
                for (const char* snap : {"on", "off"}) {
                    if (n == "1" && std::string(snap) == "off") continue; // one map does not follow the camera
                    out.push_back({{"shadow.cascades", n}, {"shadow.resolution", r}, {"shadow.cascadeSnap", snap},
                                   {"shadow.cascadeLambda", "0.75"}});
                }
        // The split scheme: more logarithmic puts the first cascade's far end nearer the camera.
        for (const char* lambda : {"0.5", "0.9", "0.97"})
            if (!quick || std::string(lambda) == "0.9")
                out.push_back({{"shadow.cascades", "4"}, {"shadow.resolution", "1024"}, {"shadow.cascadeSnap", "on"},
                               {"shadow.cascadeLambda", lambda}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto cube = c.render().createMesh(makeCube(1.0f), "bench.city.cube");
        if (!cube) return cube.error();
        mCube = *cube;
        const std::vector<CityBox> layout = cityLayout();
        auto plane = c.render().createMesh(makePlane(layout[0].scale.x, layout[0].scale.z, 1), "bench.city.ground");
        if (!plane) return plane.error();
        mPlane = *plane;
        for (int m = 0; m < kCityMaterials; ++m) {
            MaterialDesc d;
            d.name = "bench.city." + std::to_string(m);
            d.baseColor = glm::vec4(cityAlbedo(m), 1.0f);
            d.metallic = cityPbr(m).x;
            d.roughness = cityPbr(m).y;
            mReferenceMaterials[size_t(m)] = referenceMaterial(d, c.settings());
            auto material = c.render().createMaterial(d);
            if (!material) return material.error();
            mMaterials[size_t(m)] = *material;
        }
        mCubeMesh = makeCube(1.0f);
        mPlaneMesh = makePlane(layout[0].scale.x, layout[0].scale.z, 1);
        HierarchyContext& s = c.scene();
        for (const CityBox& box : layout) {
            Entity e = s.createEntity("city");
            s.add(e, Transform{.position = box.position, .scale = box.ground ? glm::vec3(1.0f) : box.scale});
            s.add(e, Render{.mesh = box.ground ? mPlane : mCube, .material = mMaterials[size_t(box.material)]});
            mEntities.push_back(e);
            mBoxes.push_back(box);
        }
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{});
        s.add(mSun, Light{.type = LightType::Directional});
        mCamera = s.createEntity("camera");
        const glm::vec3 eye{1.5f, 3.0f, 34.0f}, target{-2.0f, 0.0f, -30.0f};
        s.add(mCamera, Transform{.position = eye, .rotation = glm::quatLookAt(glm::normalize(target - eye), glm::vec3(0, 1, 0))});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(50.0f), .nearPlane = 0.1f, .farPlane = 3000.0f});
        placeSun(c);
        return updateReference(c, c.view(mCamera, 0.0));
    }
    Status run(BenchContext& c, BenchRow& row) override {
        placeSun(c);
        RenderSettings& settings = c.settings();
        settings.shadow.cacheStatic = false;
        settings.sky.enabled = false;
        settings.debugView = int(DebugView::None);
        const SceneView view = c.measure(mCamera, row, {.hdr = true});
        if (Status s = updateReference(c, view); !s) return s;
        settings.debugView = int(DebugView::ShadowFactor);
        std::vector<ImageF> pan;
        const glm::vec3 right = glm::vec3(glm::transpose(view.view)[0]);
        for (int k = 0; k <= kPanFrames; ++k) {
            SceneView moved = view;
            moved.cascadeFitShift = right * (kPanStep * float(k));
            if (!c.render().renderFrame(moved, settings, {.hdr = true})) return Error{"cascades: a frame failed"};
            pan.push_back(c.render().capturedHdr());
        }
        settings.debugView = int(DebugView::None);
        const metrics::PixelMask& mask = mReferenceAovs.hit;
        const std::vector<uint8_t> gpuLit = metrics::litMask(pan[0], kLitThreshold);
        double shimmer = 0.0, changed = 0.0, pixels = 0.0;
        for (int k = 1; k <= kPanFrames; ++k)
            for (size_t p = 0; p < mask.size(); ++p) {
                if (!mask[p]) continue;
                const double d = std::abs(double(pan[size_t(k)].rgba[4 * p]) - double(pan[size_t(k) - 1].rgba[4 * p]));
                shimmer += d;
                changed += d > 0.0 ? 1.0 : 0.0;
                pixels += 1.0;
            }
        ImageF factor = pan[0];
        for (size_t i = 0; i < factor.rgba.size(); i += 4) {
            factor.rgba[i + 1] = factor.rgba[i + 2] = factor.rgba[i];
            factor.rgba[i + 3] = 1.0f;
        }
        row.metrics = {{"misclassification", metrics::shadowMisclassification(mReferenceAovs.lit, gpuLit, mask)},
                       {"soft_misclassification",
                        metrics::shadowMisclassification(metrics::litMask(mDiscVisibility, kLitThreshold), gpuLit, mask)},
                       {"soft_rmse", metrics::rmse(factor, mDiscVisibility, mask)},
                       {"shimmer", pixels > 0.0 ? shimmer / pixels : 0.0},
                       {"shimmer_pixels", pixels > 0.0 ? changed / pixels : 0.0}};
        // A texel's size in pixels where the view is 5, 50 and 500 m deep, from the frame's cascades.
        const ShadowPass::LightFit base = ShadowPass::fitLight(view.sunDirection, view.boundsMin, view.boundsMax);
        const uint32_t res = uint32_t(std::clamp(settings.shadow.resolution, 16, 8192));
        const CascadeSet set = fitCascades(base, view, settings.shadow, res, 5.0f);
        const double tanY = 1.0 / std::abs(double(view.proj[1][1]));
        for (double depth : {5.0, 50.0, 500.0}) {
            double texel = double(base.width) / double(res);
            if (set.count > 1) {
                int i = 0;
                for (int k = 0; k < set.count - 1; ++k)
                    if (depth > set.splits[size_t(k) + 1]) i = k + 1;
                texel = depth > set.splits[size_t(set.count)] ? 0.0 : set.cascades[size_t(i)].texelWorld;
            }
            const double pixel = 2.0 * depth * tanY / double(c.height());
            row.metrics.push_back({"texel_px_" + std::to_string(int(depth)) + "m", texel / pixel});
        }
        for (int i = 0; i < kMaxCascades; ++i)
            row.metrics.push_back({"texel_m_c" + std::to_string(i),
                                   i < set.count && set.count > 1 ? set.cascades[size_t(i)].texelWorld
                                   : i == 0                       ? double(base.width) / double(res)
                                                                  : 0.0});
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (Entity e : mEntities) c.scene().destroyEntity(e);
        mEntities.clear();
        mBoxes.clear();
        for (MaterialHandle m : mMaterials) c.render().destroy(m);
        c.render().destroy(mCube);
        c.render().destroy(mPlane);
        c.scene().destroyEntity(mSun);
        c.scene().destroyEntity(mCamera);
        mReference.reset();
        mReferenceView = {};
    }
    ChartSpec chart() const override {
        return {.yMetric = "misclassification",
                .yLabel = "share of pixels lit/shadowed unlike the ray-traced hard sun",
                .title = "City: one shadow map vs cascades, misclassification against ms",
                .logY = true};
    }

private:
    void placeSun(BenchContext& c) {
        SunSettings& sun = c.settings().sun;
        sun.elevationDeg = kSunElevationDeg;
        sun.azimuthDeg = kSunAzimuthDeg;
        c.scene().get<Transform>(mSun)->rotation = glm::quatLookAt(-sunDirection(sun), glm::vec3(0, 1, 0));
        Light* light = c.scene().get<Light>(mSun);
        light->color = sun.color;
        light->intensity = sun.intensity;
    }

    Status updateReference(BenchContext& c, const SceneView& view) {
        if (mReference && mReferenceView == view.proj * view.view && mReferenceSize == glm::uvec2(c.width(), c.height()))
            return {};
        ReferenceScene scene;
        for (size_t i = 0; i < mBoxes.size(); ++i)
            scene.meshes.push_back({.mesh = mBoxes[i].ground ? mPlaneMesh : mCubeMesh,
                                    .world = c.scene().get<Transform>(mEntities[i])->world,
                                    .material = mReferenceMaterials[size_t(mBoxes[i].material)]});
        scene.sun = {.toSun = glm::normalize(view.sunDirection), .color = sunColorAtGround(view, c.settings()),
                     .intensity = view.sunIntensity};
        scene.view = view.view;
        scene.proj = view.proj;
        mReference = std::make_unique<ReferenceRenderer>(scene);
        mReferenceView = view.proj * view.view;
        mReferenceSize = glm::uvec2(c.width(), c.height());
        mReferenceAovs = mReference->renderAovs(c.width(), c.height());
        scene.sun.angularDiameterDeg = c.settings().sun.angularDiameterDeg;
        auto tracer = PathTracer::create(scene);
        if (!tracer) return tracer.error();
        mDiscVisibility = (*tracer)->sunVisibility({.width = c.width(), .height = c.height()}, kDiscSamples);
        return {};
    }

    MeshHandle mCube, mPlane;
    MeshData mCubeMesh, mPlaneMesh;
    std::array<MaterialHandle, kCityMaterials> mMaterials{};
    std::array<ReferenceMaterial, kCityMaterials> mReferenceMaterials{};
    std::vector<Entity> mEntities;
    std::vector<CityBox> mBoxes;
    Entity mSun, mCamera;
    std::unique_ptr<ReferenceRenderer> mReference;
    glm::mat4 mReferenceView{0.0f};
    glm::uvec2 mReferenceSize{0};
    ReferenceAovs mReferenceAovs;
    ImageF mDiscVisibility;
};

} // namespace

std::unique_ptr<Experiment> makeCascadeExperiment() { return std::make_unique<CascadeExperiment>(); }

} // namespace penumbra
