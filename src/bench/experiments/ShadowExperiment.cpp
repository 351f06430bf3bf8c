// SPDX-License-Identifier: MIT
// shadows: shadow-map resolution 256..8192 x filter (hard, PCF 3x3 / 5x5 / 7x7, rotated Poisson,
// PCSS at two sample budgets) -> how often the
// GPU's lit/shadowed state disagrees with the CPU ray tracer's hard shadow rays, and the HDR
// error against its image, per GPU ms. Scene: a ground plane, a box, a sphere and a thin pillar
// under a 35-degree sun; the reference traces the very same meshes and world matrices. A second
// reference scores the shadow term against the sun as it is, a disc of sun.angularDiameter: the
// share of the disc each pixel's surface sees (PathTracer::sunVisibility, Embree).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "reference/ImageMetrics.h"
#include "bench/AdaptiveTruth.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceRenderer.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace penumbra {
namespace {

constexpr float kSunElevationDeg = 35.0f;
// Shadows fall toward -X (slightly +Z), across the view; off the axes so no edge lines up with
// the shadow map's texel grid.
constexpr float kSunAzimuthDeg = 110.0f;
// The GPU's shadow factor is filtered; at or above this it counts as lit.
constexpr float kLitThreshold = 0.5f;
// Rays over the sun's disc per pixel: the visibility's standard error is at most 0.5/sqrt(256)
// = 0.031 in a penumbra, well under the PCF errors it scores (0.05-0.2).
constexpr uint32_t kDiscSamples = 256;

struct ObjectSpec {
    const char* name;
    MeshData mesh;
    glm::vec3 position;
    float yawDeg;
    glm::vec3 scale;
    glm::vec3 albedo;
};

struct SceneObject {
    MeshData mesh; // kept for the reference
    ReferenceMaterial material;
    MeshHandle gpuMesh;
    MaterialHandle gpuMaterial;
    Entity entity;
};

// What the reference image depends on; shadow settings are not part of it.
struct ReferenceKey {
    glm::mat4 view{0.0f}, proj{0.0f};
    glm::vec3 toSun{0.0f}, sunColor{0.0f}, ambient{0.0f};
    float sunIntensity = 0.0f;
    float sunDiameterDeg = 0.0f;
    uint32_t width = 0, height = 0;
    bool operator==(const ReferenceKey&) const = default;
};

class ShadowExperiment final : public Experiment {
public:
    std::string name() const override { return "shadows"; }
    std::string description() const override {
        return "shadow-map resolution 256..8192 x filter (hard, PCF 3x3/5x5/7x7, rotated Poisson, PCSS): misclassification "
               "and HDR RMSE vs ms";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        const std::vector<std::string> resolutions = quick ? std::vector<std::string>{"256", "1024"}
                                                           : std::vector<std::string>{"256", "512", "1024", "2048", "4096", "8192"};
        const std::vector<std::string> filters = quick ? std::vector<std::string>{"hard", "pcf3x3"}
                                                       : std::vector<std::string>{"hard", "pcf3x3", "pcf5x5", "pcf7x7", "poisson"};
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const auto& r : resolutions) {
            for (const auto& f : filters)
                out.push_back({{"shadow.resolution", r}, {"shadow.filter", f}});
            // PCSS at about the fetches of PCF 5x5 (9 gathers: 4 + 8 here) and of 7x7 (16: 8 + 16).
            out.push_back({{"shadow.resolution", r}, {"shadow.filter", "pcss"}, {"shadow.pcssBlockerSamples", "4"},
                           {"shadow.pcssFilterSamples", "8"}});
            if (!quick)
                out.push_back({{"shadow.resolution", r}, {"shadow.filter", "pcss"}, {"shadow.pcssBlockerSamples", "8"},
                               {"shadow.pcssFilterSamples", "16"}});
        }
        return out;
    }
    Status setUp(BenchContext& c) override {
        std::vector<ObjectSpec> specs;
        specs.push_back({"ground", makePlane(30.0f, 30.0f, 1), {0, 0, 0}, 0.0f, {1, 1, 1}, {0.7f, 0.7f, 0.7f}});
        specs.push_back({"box", makeCube(2.0f), {2.5f, 1.0f, -3.5f}, 25.0f, {1, 1, 1}, {0.8f, 0.35f, 0.25f}});
        specs.push_back({"sphere", makeUvSphere(1.0f, 48, 24), {2.0f, 1.0f, 0.5f}, 0.0f, {1, 1, 1}, {0.25f, 0.45f, 0.8f}});
        // 0.2 m thick, near one texel of a 256 map: wide PCF kernels wash its shadow out.
        specs.push_back({"pillar", makeCube(1.0f), {2.5f, 2.0f, 4.0f}, 40.0f, {0.2f, 4.0f, 0.2f}, {0.85f, 0.8f, 0.6f}});
        HierarchyContext& s = c.scene();
        for (ObjectSpec& spec : specs) {
            SceneObject o;
            auto mesh = c.render().createMesh(spec.mesh, std::string("bench.") + spec.name);
            if (!mesh) return mesh.error();
            o.gpuMesh = *mesh;
            MaterialDesc d;
            d.name = std::string("bench.") + spec.name;
            d.baseColor = glm::vec4(spec.albedo, 1.0f);
            o.material = referenceMaterial(d, c.settings());
            auto material = c.render().createMaterial(d);
            if (!material) return material.error();
            o.gpuMaterial = *material;
            o.entity = s.createEntity(spec.name);
            s.add(o.entity, Transform{.position = spec.position,
                                      .rotation = glm::angleAxis(glm::radians(spec.yawDeg), glm::vec3(0, 1, 0)),
                                      .scale = spec.scale});
            s.add(o.entity, Render{.mesh = o.gpuMesh, .material = o.gpuMaterial});
            o.mesh = std::move(spec.mesh);
            mObjects.push_back(std::move(o));
        }
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{});
        s.add(mSun, Light{.type = LightType::Directional});
        mCamera = s.createEntity("camera");
        const glm::vec3 eye{-0.5f, 10.0f, -8.5f}, target{-0.5f, 0.5f, 0.6f};
        s.add(mCamera, Transform{.position = eye, .rotation = glm::quatLookAt(glm::normalize(target - eye), glm::vec3(0, 1, 0))});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(50.0f)});
        placeSun(c);
        // The BVH build and the reference images, once; run() redoes them only if what they show changed.
        return updateReference(c, c.view(mCamera, 0.0));
    }
    Status run(BenchContext& c, BenchRow& row) override {
        placeSun(c);
        RenderSettings& settings = c.settings();
        // The same for every case, so not in cases() (whose keys label the chart): the shadow pass
        // runs, and is timed, every frame; nothing is drawn behind the scene.
        settings.shadow.cacheStatic = false;
        settings.sky.enabled = false;
        settings.debugView = int(DebugView::None);
        const SceneView view = c.measure(mCamera, row, {.hdr = true});
        const ImageF hdr = c.render().capturedHdr();
        settings.debugView = int(DebugView::ShadowFactor);
        const bool drawn = c.render().renderFrame(view, settings, {.hdr = true});
        settings.debugView = int(DebugView::None);
        if (!drawn || hdr.rgba.empty()) return Error{"shadows: the frame could not be rendered"};
        const ImageF shadowFactor = c.render().capturedHdr();
        const std::vector<uint8_t> gpuLit = metrics::litMask(shadowFactor, kLitThreshold);
        if (Status s = updateReference(c, view); !s) return s;
        const metrics::PixelMask& mask = mReferenceAovs.hit;
        ImageF gpuFactor = shadowFactor; // the red channel is the shadow factor; compare it alone
        for (size_t i = 0; i < gpuFactor.rgba.size(); i += 4) {
            gpuFactor.rgba[i + 1] = gpuFactor.rgba[i + 2] = gpuFactor.rgba[i];
            gpuFactor.rgba[i + 3] = 1.0f;
        }
        row.metrics = {{"misclassification", metrics::shadowMisclassification(mReferenceAovs.lit, gpuLit, mask)},
                       {"soft_misclassification",
                        metrics::shadowMisclassification(metrics::litMask(mDiscVisibility, kLitThreshold), gpuLit, mask)},
                       {"soft_rmse", metrics::rmse(gpuFactor, mDiscVisibility, mask)},
                       // The disc share's binomial noise; noise_ok: under a tenth of soft_rmse.
                       {"soft_noise_rms", visibilityNoiseRms(mDiscVisibility, kDiscSamples, mask)},
                       {"rmse_hdr", metrics::rmse(hdr, mReferenceHdr, mask)},
                       {"psnr_hdr", metrics::psnr(hdr, mReferenceHdr, mReferencePeak, mask)},
                       {"ssim", metrics::ssim(hdr, mReferenceHdr, mReferencePeak, mask)}};
        row.metrics.push_back({"noise_ok", row.metric("soft_noise_rms") < kNoiseRule * row.metric("soft_rmse") ? 1.0 : 0.0});
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (const SceneObject& o : mObjects) {
            c.scene().destroyEntity(o.entity);
            c.render().destroy(o.gpuMaterial);
            c.render().destroy(o.gpuMesh);
        }
        mObjects.clear();
        c.scene().destroyEntity(mSun);
        c.scene().destroyEntity(mCamera);
        mReference.reset();
        mReferenceKey = {};
    }
    ChartSpec chart() const override {
        return {.yMetric = "soft_rmse",
                .yLabel = "RMSE of the shadow term against the disc sun's (path-traced visibility)",
                .title = "Shadow maps: resolution x filter, cost against error under a 0.53-degree sun",
                .logY = true};
    }

private:
    // Settings are reset before every case: the sun (direction, colour, intensity) comes back here.
    void placeSun(BenchContext& c) {
        SunSettings& sun = c.settings().sun;
        sun.elevationDeg = kSunElevationDeg;
        sun.azimuthDeg = kSunAzimuthDeg;
        c.scene().get<Transform>(mSun)->rotation = glm::quatLookAt(-sunDirection(sun), glm::vec3(0, 1, 0));
        Light* light = c.scene().get<Light>(mSun);
        light->color = sun.color;
        light->intensity = sun.intensity;
    }

    // Precondition: the scene's world matrices are those `view` was extracted with.
    Status updateReference(BenchContext& c, const SceneView& view) {
        const SunSettings& sun = c.settings().sun;
        const ReferenceKey key{.view = view.view, .proj = view.proj, .toSun = glm::normalize(view.sunDirection),
                               .sunColor = sunColorAtGround(view, c.settings()),
                               .ambient = sun.ambientColor * sun.ambientIntensity,
                               .sunIntensity = view.sunIntensity, .sunDiameterDeg = sun.angularDiameterDeg,
                               .width = c.width(), .height = c.height()};
        if (mReference && key == mReferenceKey) return {};
        ReferenceScene scene;
        for (const SceneObject& o : mObjects)
            scene.meshes.push_back({.mesh = o.mesh, .world = c.scene().get<Transform>(o.entity)->world, .material = o.material});
        scene.sun = {.toSun = key.toSun, .color = key.sunColor, .intensity = key.sunIntensity};
        scene.ambient = key.ambient;
        scene.view = key.view;
        scene.proj = key.proj;
        mReference = std::make_unique<ReferenceRenderer>(scene);
        mReferenceKey = key;
        mReferenceHdr = mReference->render(key.width, key.height);
        mReferenceAovs = mReference->renderAovs(key.width, key.height);
        // PSNR peak and SSIM dynamic range: the brightest reference channel on a hit pixel.
        mReferencePeak = metrics::brightestChannel(mReferenceHdr, mReferenceAovs.hit);
        scene.sun.angularDiameterDeg = key.sunDiameterDeg;
        auto tracer = PathTracer::create(scene);
        if (!tracer) return tracer.error();
        mDiscVisibility = (*tracer)->sunVisibility({.width = key.width, .height = key.height}, kDiscSamples);
        return {};
    }

    std::vector<SceneObject> mObjects;
    Entity mSun, mCamera;
    std::unique_ptr<ReferenceRenderer> mReference;
    ReferenceKey mReferenceKey;
    ImageF mReferenceHdr;
    ImageF mDiscVisibility; // 0..1 in rgb: the share of the sun's disc each pixel's surface sees
    ReferenceAovs mReferenceAovs;
    double mReferencePeak = 1.0;
};

} // namespace

std::unique_ptr<Experiment> makeShadowExperiment() { return std::make_unique<ShadowExperiment>(); }

} // namespace penumbra
