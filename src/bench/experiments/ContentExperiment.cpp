// SPDX-License-Identifier: MIT
// content: real-content scenes (`engine`: 2CylinderEngine, `shapes53k`: the reference sample's
// size) with the shadow map re-rendered every frame -> each pass's GPU ms, what the pipeline
// statistics counted, and its floor at this device's unit costs (FloorModel) with the ratio.
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/FloorModel.h"
#include "penumbra/hierarchy/Components.h"

#include <vector>

namespace penumbra {
namespace {

class ContentExperiment final : public Experiment {
public:
    std::string name() const override { return "content"; }
    std::string description() const override {
        return "engine (121k triangles) and shapes53k scenes: each pass against its floor (--bench floor's unit costs)";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const char* scene : quick ? std::vector<const char*>{"shapes53k"}
                                       : std::vector<const char*>{"shapes53k", "engine", "grid65k"})
            for (const char* cull : {"true", "false"}) out.push_back({{"x.scene", scene}, {"render.frustumCulling", cull}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        auto units = measureUnitCosts(c.render(), c.width(), c.height(), c.options().quick);
        if (!units) return units.error();
        mUnits = *units;
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const std::string scene = c.caseValue("x.scene", "shapes53k");
        if (scene != mLoaded.name) release(c);
        if (mLoaded.entities.empty()) {
            auto loaded = buildDemoScene(scene, c.scene(), c.render(), &c.settings().water);
            if (!loaded) return loaded.error();
            mLoaded = std::move(*loaded);
        }
        for (const auto& [key, value] : mLoaded.settings) (void)c.set(key, value);
        RenderSettings& settings = c.settings();
        settings.shadow.cacheStatic = false;
        CameraController camera;
        camera.setOrbit(mLoaded.focus, mLoaded.distance, mLoaded.yawDeg, mLoaded.pitchDeg);
        if (Transform* t = c.scene().get<Transform>(mLoaded.camera)) camera.apply(*t);
        aimSun(c.scene(), mLoaded.sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
        const SceneView view = c.measure(mLoaded.camera, row, {});
        // Counts: one frame as measured, one without the sky (the fragments that shade geometry).
        c.render().renderFrame(view, settings, {.passCounters = true});
        const RenderStats all = c.render().stats();
        const bool sky = settings.sky.enabled;
        settings.sky.enabled = false;
        c.render().renderFrame(view, settings, {.passCounters = true});
        settings.sky.enabled = sky;
        const RenderStats geometry = c.render().stats();

        const PassDraws& shadowDraws = all.passDraws[size_t(PassId::Shadow)];
        const PassDraws& sceneDrawn = all.passDraws[size_t(PassId::Scene)];
        const double casters = shadowDraws.calls;
        const double sceneDraws = sceneDrawn.calls;
        const PassCounters& shadow = all.passCounters[size_t(PassId::Shadow)];
        const PassCounters& sceneCounts = all.passCounters[size_t(PassId::Scene)];
        const PassCounters& post = all.passCounters[size_t(PassId::Post)];
        const double geometryFragments = double(geometry.passCounters[size_t(PassId::Scene)].fragmentShaderInvocations);
        const double gathers = settings.shadow.enabled ? 4.0 : 0.0; // PCF 3x3: four gathers a fragment
        // Every scene fragment writes colour and depth; geometry fragments also gather the map.
        const double sceneFloor =
            passFloorMs(mUnits, sceneCounts, {.fullVertex = true, .culledShare = 0.5,
                                              .fragmentCost = mUnits.colourFragment + mUnits.depthFragment,
                                              .draws = sceneDraws}) +
            geometryFragments * gathers * mUnits.gatherD16 * 1e-6;
        const double shadowFloor =
            passFloorMs(mUnits, shadow, {.fullVertex = false, .culledShare = 0.5, .fragmentCost = mUnits.depthFragment,
                                         .draws = casters});
        const double postFloor = passFloorMs(mUnits, post, {.fullVertex = false,
                                                             .fragmentCost = mUnits.fetchRgba16f + mUnits.colourFragment});
        auto ratio = [](double ms, double floor) { return floor > 0.0 && ms > 0.0 ? ms / floor : 0.0; };
        const double shadowMs = row.gpuMedianMs[size_t(PassId::Shadow)];
        const double sceneMs = row.gpuMedianMs[size_t(PassId::Scene)];
        const double postMs = row.gpuMedianMs[size_t(PassId::Post)];
        row.metrics = {{"draws", double(shadowDraws.calls + sceneDrawn.calls)},
                       {"draws_culled", double(all.drawsCulled)},
                       {"shadow_items", double(shadowDraws.items)},
                       {"shadow_calls", double(shadowDraws.calls)},
                       {"shadow_culled", double(shadowDraws.culled)},
                       {"scene_items", double(sceneDrawn.items)},
                       {"scene_calls", double(sceneDrawn.calls)},
                       {"scene_culled", double(sceneDrawn.culled)},
                       {"shadow_triangles", double(shadow.primitives)},
                       {"shadow_vertices_shaded", double(shadow.vertexShaderInvocations)},
                       {"shadow_fragments", double(shadow.fragmentShaderInvocations)},
                       {"shadow_floor_ms", shadowFloor},
                       {"shadow_over_floor", ratio(shadowMs, shadowFloor)},
                       {"scene_triangles", double(sceneCounts.primitives)},
                       {"scene_vertices_shaded", double(sceneCounts.vertexShaderInvocations)},
                       {"scene_fragments", double(sceneCounts.fragmentShaderInvocations)},
                       {"scene_geometry_fragments", geometryFragments},
                       {"scene_floor_ms", sceneFloor},
                       {"scene_over_floor", ratio(sceneMs, sceneFloor)},
                       {"post_floor_ms", postFloor},
                       {"post_over_floor", ratio(postMs, postFloor)}};
        return {};
    }
    void tearDown(BenchContext& c) override { release(c); }
    ChartSpec chart() const override {
        return {.yMetric = "scene_over_floor",
                .yLabel = "scene pass / its floor",
                .title = "Real content: frame time and how far the scene pass is from its floor"};
    }

private:
    void release(BenchContext& c) {
        if (!mLoaded.entities.empty()) releaseScene(mLoaded, c.scene(), c.render());
        mLoaded = LoadedScene{};
    }
    UnitCosts mUnits;
    LoadedScene mLoaded;
};

} // namespace

std::unique_ptr<Experiment> makeContentExperiment() { return std::make_unique<ContentExperiment>(); }

} // namespace penumbra
