// SPDX-License-Identifier: MIT
// Point and spot lights: Forward+, deferred and clustered must give the image of brute-force
// forward (max 1/255 on >= 99.9 % of pixels) in scenes where culling is easy to get wrong, and
// forward must agree with the CPU reference renderer (an independent implementation).
#include "penumbra/hierarchy/Primitives.h"
#include "reference/ReferenceRenderer.h"
#include "render/LightPlan.h"
#include "support/HeadlessFixture.h"
#include "support/ImageCompare.h"

#include "interop.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace penumbra {
namespace {

constexpr uint32_t kWidth = 200, kHeight = 110; // partial tiles in both directions
const glm::vec3 kEye{0.0f, 2.2f, 9.0f}, kTarget{0.0f, 0.6f, 0.0f};

struct Object {
    MeshData data;
    glm::vec3 position, scale;
    ReferenceMaterial material;
};

class LightPipelines : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(kWidth, kHeight);
        mCamera = addCamera(kEye, kTarget, 55.0f);
        // Near blocks in front of a far ground and wall: tiles span large depth ranges.
        add(makePlane(30.0f, 30.0f, 4), {0, 0, 0}, glm::vec3(1.0f), {0.5f, 0.5f, 0.5f}, 0.3f, 32.0f);
        add(makeCube(1.0f), {0, 3, -12}, {30, 6, 1}, {0.6f, 0.55f, 0.5f}, 0.1f, 8.0f);
        add(makeCube(1.0f), {-1.5f, 0.6f, 5.0f}, {0.6f, 1.2f, 0.6f}, {0.8f, 0.3f, 0.2f}, 0.5f, 48.0f);
        add(makeCube(1.0f), {2.0f, 1.0f, 3.0f}, {0.8f, 2.0f, 0.8f}, {0.2f, 0.6f, 0.8f}, 0.5f, 64.0f);
        add(makeUvSphere(0.8f, 32, 16), {0.5f, 0.8f, 0.0f}, glm::vec3(1.0f), {0.9f, 0.9f, 0.3f}, 0.8f, 96.0f);
        add(makeCube(1.0f), {-4.0f, 1.5f, -4.0f}, {1.0f, 3.0f, 1.0f}, {0.7f, 0.7f, 0.7f}, 0.2f, 16.0f);
        mSettings.sun.elevationDeg = 30.0f;
        mSettings.sun.intensity = 0.3f;
        mSettings.sun.ambientIntensity = 0.1f;
        mSun = addSun(sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
    }

    void add(MeshData data, glm::vec3 position, glm::vec3 scale, glm::vec3 albedo, float spec, float shininess) {
        auto mesh = mRender->createMesh(data, "object");
        ASSERT_TRUE(mesh.ok());
        addObject(*mesh, material(albedo, spec, shininess), position, scale);
        // The reference shades what the GPU does: the default model (PBR) with the roughness the
        // fixture's material() derives from the shininess.
        mObjects.push_back({std::move(data), position, scale,
                            {.albedo = albedo,
                             .specular = spec,
                             .shininess = shininess,
                             .model = MaterialModel::MetallicRoughness,
                             .roughness = roughnessFromShininess(shininess)}});
    }

    Entity point(glm::vec3 p, glm::vec3 color, float intensity, float range) {
        Entity e = mScene.createEntity("point");
        mScene.add(e, Transform{.position = p});
        mScene.add(e, Light{.type = LightType::Point, .color = color, .intensity = intensity, .range = range});
        return e;
    }

    Entity spot(glm::vec3 p, glm::vec3 dir, glm::vec3 color, float intensity, float range, float innerDeg = 20.0f,
                float outerDeg = 35.0f) {
        Entity e = mScene.createEntity("spot");
        mScene.add(e, Transform{.position = p, .rotation = glm::quatLookAt(glm::normalize(dir), std::abs(dir.y) > 0.99f * glm::length(dir) ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0))});
        mScene.add(e, Light{.type = LightType::Spot, .color = color, .intensity = intensity, .range = range,
                            .innerConeRad = glm::radians(innerDeg), .outerConeRad = glm::radians(outerDeg)});
        return e;
    }

    // Deterministic scatter of n lights over the ground, a quarter of them spots.
    void scatter(uint32_t n, float range) {
        for (uint32_t i = 0; i < n; ++i) {
            const float u = std::fmod(0.5f + 0.7548776f * float(i), 1.0f), v = std::fmod(0.5f + 0.5698403f * float(i), 1.0f);
            const glm::vec3 p{(u - 0.5f) * 16.0f, 0.3f + 1.5f * v, (v - 0.5f) * 16.0f};
            const glm::vec3 c{0.3f + 0.7f * u, 0.3f + 0.7f * v, 1.0f - 0.6f * u};
            if (i % 4 == 3) spot(p, {0.2f, -1.0f, 0.1f}, c, 3.0f, range);
            else point(p, c, 2.0f, range);
        }
    }

    Image8 render(LightPipeline pipeline, CaptureRequest capture = {.display = true}) {
        RenderSettings s = mSettings;
        s.lighting.pipeline = int(pipeline);
        // Two frames: the second uses light lists grown after the first reported an overflow.
        renderOnce(mCamera, s, {});
        renderOnce(mCamera, s, capture);
        EXPECT_EQ(mRender->stats().lightPipeline, pipeline);
        return mRender->capturedDisplay();
    }

    void expectPipelinesMatchForward(const std::string& name) {
        const Image8 forward = render(LightPipeline::Forward);
        (void)writePng(outDir() + "/lights-" + name + "-forward.png", forward);
        for (LightPipeline p : {LightPipeline::ForwardPlus, LightPipeline::Deferred, LightPipeline::Clustered}) {
            const Image8 image = render(p);
            const CompareResult r = compareImages(image, forward, 1);
            EXPECT_GE(r.fractionWithin, 0.999) << name << ": " << lightPipelineName(p) << " differs from forward on "
                                              << r.pixelsOver << " pixels (max " << r.maxChannelDiff << "/255)";
            if (r.fractionWithin < 0.999) {
                const std::string base = outDir() + "/lights-" + name + "-" + lightPipelineName(p);
                (void)writePng(base + ".png", image);
                (void)writePng(base + "-diff.png", makeDiffImage(image, forward, 1));
            }
        }
        // The picture is not trivially dark: point and spot lights add visible light.
        uint64_t bright = 0;
        for (size_t i = 0; i < forward.rgba.size(); i += 4) bright += forward.rgba[i] + forward.rgba[i + 1] > 120;
        EXPECT_GT(bright, forward.rgba.size() / 4 / 50) << name;
    }

    RenderSettings mSettings;
    Entity mCamera, mSun;
    std::vector<Object> mObjects;
};

TEST_F(LightPipelines, MatchForwardAcrossDepthDiscontinuities) {
    scatter(48, 3.0f);
    expectPipelinesMatchForward("discontinuities");
}

// PCSS (its blocker search reads the raw depth map, its receiver plane the normal) shades alike
// in every pipeline, fragment and compute deferred included.
TEST_F(LightPipelines, MatchForwardWithPcssShadows) {
    mSettings.shadow.pcfRadius = PENUMBRA_SHADOW_PCSS;
    mSettings.sun.angularDiameterDeg = 3.0f;
    mSettings.sun.intensity = 1.5f;
    scatter(12, 3.0f);
    expectPipelinesMatchForward("pcss");
    mSettings.lighting.deferredShading = 0;
    const Image8 compute = render(LightPipeline::Deferred);
    mSettings.lighting.deferredShading = 1;
    const CompareResult r = compareImages(compute, render(LightPipeline::Forward), 1);
    EXPECT_GE(r.fractionWithin, 0.999) << "compute deferred differs on " << r.pixelsOver << " pixels";
}

TEST_F(LightPipelines, MatchForwardWithLightsAtAndAroundTheCamera) {
    const glm::vec3 forward = glm::normalize(kTarget - kEye);
    point(kEye, {1.0f, 0.8f, 0.6f}, 2.0f, 6.0f);                    // at the camera
    point(kEye + forward * 0.05f, {0.5f, 1.0f, 0.5f}, 2.0f, 4.0f);   // straddling the near plane
    point(kEye - forward * 1.5f, {0.6f, 0.6f, 1.0f}, 3.0f, 5.0f);    // behind it, reaching in front
    spot(kEye + glm::vec3(0.5f, 0.0f, 0.0f), forward, {1.0f, 0.5f, 0.2f}, 4.0f, 12.0f);
    scatter(12, 2.5f);
    expectPipelinesMatchForward("camera");
}

TEST_F(LightPipelines, MatchForwardWithZeroRadiusAndScreenCoveringLights) {
    point({0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 0.0f);       // zero radius: no light at all
    point({1.0f, 0.5f, 2.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 1e-5f);      // next to nothing
    spot({-1.0f, 2.0f, 2.0f}, {0.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 0.0f);
    point({0.0f, 6.0f, 2.0f}, {0.4f, 0.4f, 0.5f}, 8.0f, 1000.0f);    // covers the screen
    point({3.0f, 2.0f, -2.0f}, {0.6f, 0.3f, 0.2f}, 6.0f, 500.0f);
    // Spots are culled by the sphere around their cone: narrow, wide (over 45 degrees) and a half space.
    spot({-2.0f, 1.5f, 3.0f}, {0.3f, -1.0f, 0.2f}, {0.2f, 1.0f, 0.4f}, 40.0f, 4.0f, 5.0f, 12.0f);
    spot({2.0f, 1.2f, 1.0f}, {-0.5f, -1.0f, 0.3f}, {1.0f, 0.4f, 1.0f}, 40.0f, 3.0f, 50.0f, 70.0f);
    spot({-3.0f, 0.6f, -1.0f}, {1.0f, -0.2f, 0.0f}, {0.5f, 0.8f, 1.0f}, 40.0f, 3.0f, 80.0f, 95.0f);
    spot({0.0f, 0.8f, 2.0f}, {0.0f, -1.0f, 0.0f}, {1.0f, 0.9f, 0.3f}, 40.0f, 5.0f, 15.0f, 25.0f); // lit near its apex
    scatter(8, 2.0f);
    expectPipelinesMatchForward("ranges");
}

TEST_F(LightPipelines, OverflowingListsFallBackToEveryLightAndGrow) {
    scatter(300, 40.0f); // every light touches every cell: 300 > the initial 64 per list
    RenderSettings s = mSettings;
    s.lighting.pipeline = int(LightPipeline::ForwardPlus);
    renderOnce(mCamera, s, {.display = true, .countLights = true}); // the first frame: lists overflow
    const RenderStats first = mRender->stats();
    EXPECT_GT(first.lightOverflowCells, 0u) << "the first frame's lists should overflow";
    EXPECT_EQ(first.lightMaxPerCell, 300u);
    const Image8 overflowed = mRender->capturedDisplay();
    const Image8 forward = render(LightPipeline::Forward);
    EXPECT_GE(compareImages(overflowed, forward, 1).fractionWithin, 0.999);
    s.lighting.pipeline = int(LightPipeline::Clustered);
    for (int i = 0; i < 3; ++i) renderOnce(mCamera, s, {});
    const Image8 grown = render(LightPipeline::Clustered, {.display = true, .countLights = true});
    EXPECT_EQ(mRender->stats().lightOverflowCells, 0u) << "lists should have grown to hold 300 lights";
    EXPECT_GE(mRender->stats().lightListCapacity, 300u);
    EXPECT_GE(compareImages(grown, forward, 1).fractionWithin, 0.999);
}

TEST_F(LightPipelines, DeferredOverflowingTilesFallBackToEveryLight) {
    scatter(300, 40.0f);
    RenderSettings s = mSettings;
    s.lighting.pipeline = int(LightPipeline::Deferred);
    renderOnce(mCamera, s, {.display = true, .countLights = true}); // first frame: lists of 64 overflow
    EXPECT_GT(mRender->stats().lightOverflowCells, 0u);
    const Image8 deferred = mRender->capturedDisplay();
    const Image8 forward = render(LightPipeline::Forward);
    EXPECT_GE(compareImages(deferred, forward, 1).fractionWithin, 0.999);
}

TEST_F(LightPipelines, DeferredShadesFewLightsWithoutTilesAndMatchesForward) {
    point(kEye, {1.0f, 0.8f, 0.6f}, 2.0f, 6.0f); // at the camera
    spot({-1.0f, 2.0f, 1.0f}, {0.2f, -1.0f, 0.1f}, {1.0f, 0.9f, 0.3f}, 6.0f, 6.0f);
    point({0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 0.0f); // zero radius
    scatter(kUntiledDeferredLights - 3, 3.0f);
    for (int fragment : {0, 1}) {
        mSettings.lighting.deferredShading = fragment;
        const Image8 deferred = render(LightPipeline::Deferred, {.display = true, .countLights = true});
        const RenderStats stats = mRender->stats();
        EXPECT_EQ(stats.lightListCapacity, 0u) << "no tile lists for " << kUntiledDeferredLights << " lights";
        EXPECT_GT(stats.lightsPerPixel, 0.5 * kUntiledDeferredLights) << "every light on every covered pixel";
        const CompareResult r = compareImages(deferred, render(LightPipeline::Forward), 1);
        EXPECT_GE(r.fractionWithin, 0.999) << "fragment " << fragment << ": " << r.pixelsOver << " pixels over, max "
                                           << r.maxChannelDiff;
    }
}

TEST_F(LightPipelines, DeferredFragmentAndComputeShadingGiveTheSameImage) {
    scatter(40, 3.0f);
    // Without the sky, what nothing was drawn on stays black in both (the fragment pass runs right
    // after a frame with the sky, whose pixels a pass that did not write them would still show).
    for (bool sky : {true, false}) {
        mSettings.sky.enabled = sky;
        mSettings.lighting.deferredShading = 1;
        const Image8 fragment = render(LightPipeline::Deferred);
        mSettings.lighting.deferredShading = 0;
        const Image8 compute = render(LightPipeline::Deferred);
        const CompareResult r = compareImages(fragment, compute, 0);
        EXPECT_EQ(r.pixelsOver, 0u) << "sky " << sky << ": max difference " << r.maxChannelDiff;
    }
}

TEST_F(LightPipelines, CullingEvaluatesFewerLightsThanForward) {
    scatter(64, 2.0f);
    render(LightPipeline::Forward, {.countLights = true});
    const double forward = mRender->stats().lightsPerPixel;
    // Every drawn fragment evaluates all 64; most of the screen is geometry.
    EXPECT_GT(forward, 0.5 * 64.0);
    for (LightPipeline p : {LightPipeline::ForwardPlus, LightPipeline::Deferred, LightPipeline::Clustered}) {
        render(p, {.countLights = true});
        const double culled = mRender->stats().lightsPerPixel;
        EXPECT_GT(culled, 0.0) << lightPipelineName(p);
        EXPECT_LT(culled, 0.25 * forward) << lightPipelineName(p);
    }
}

TEST_F(LightPipelines, HeatMapShowsLightsPerCell) {
    mSettings.debugView = int(DebugView::LightCount);
    const Image8 none = render(LightPipeline::ForwardPlus);
    uint64_t lit = 0;
    for (size_t i = 0; i < none.rgba.size(); i += 4) lit += none.rgba[i] + none.rgba[i + 1] + none.rgba[i + 2] > 0;
    scatter(32, 3.0f);
    for (LightPipeline p : {LightPipeline::ForwardPlus, LightPipeline::Clustered, LightPipeline::Deferred}) {
        const Image8 heat = render(p);
        uint64_t hot = 0;
        for (size_t i = 0; i < heat.rgba.size(); i += 4) hot += heat.rgba[i] + heat.rgba[i + 1] + heat.rgba[i + 2] > 30;
        EXPECT_GT(hot, lit + heat.rgba.size() / 4 / 10) << lightPipelineName(p);
    }
}

TEST_F(LightPipelines, ForwardMatchesTheCpuReference) {
    mSettings.sun.intensity = 0.0f;
    mSettings.sun.ambientIntensity = 0.0f;
    mScene.get<Light>(mSun)->intensity = 0.0f;
    mSettings.sky.enabled = false;
    ReferenceScene ref;
    ref.sun.intensity = 0.0f;
    auto addPoint = [&](glm::vec3 p, glm::vec3 c, float i, float r) {
        point(p, c, i, r);
        ref.pointLights.push_back({p, c, i, r});
    };
    addPoint({-2.0f, 1.5f, 2.0f}, {1.0f, 0.7f, 0.4f}, 4.0f, 6.0f);
    addPoint({2.5f, 0.7f, 1.0f}, {0.4f, 0.8f, 1.0f}, 3.0f, 4.0f);
    addPoint({0.0f, 2.5f, -3.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 9.0f);
    const glm::vec3 spotPos{1.0f, 3.0f, 4.0f}, spotDir = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
    spot(spotPos, spotDir, {1.0f, 0.3f, 0.3f}, 6.0f, 8.0f);
    ref.spotLights.push_back({spotPos, spotDir, {1.0f, 0.3f, 0.3f}, 6.0f, 8.0f, std::cos(glm::radians(20.0f)),
                              std::cos(glm::radians(35.0f))});
    for (const Object& o : mObjects) {
        const glm::mat4 world = glm::scale(glm::translate(glm::mat4(1.0f), o.position), o.scale);
        ref.meshes.push_back({o.data, world, o.material, true});
    }
    RenderSettings s = mSettings;
    s.lighting.pipeline = int(LightPipeline::Forward);
    const SceneView view = renderOnce(mCamera, s, {.hdr = true});
    ref.view = view.view;
    ref.proj = view.proj;
    ReferenceOptions options;
    options.localShadows = false;
    const ReferenceRenderer reference(ref);
    const ImageF expected = reference.render(kWidth, kHeight, options);
    const ReferenceAovs aovs = reference.renderAovs(kWidth, kHeight, options);
    const ImageF& actual = mRender->capturedHdr();
    ASSERT_EQ(actual.rgba.size(), expected.rgba.size());
    // Interior pixels (all 3x3 neighbours hit): silhouettes rasterise differently from rays.
    uint64_t compared = 0, close = 0;
    double brightest = 0.0;
    for (uint32_t y = 1; y + 1 < kHeight; ++y)
        for (uint32_t x = 1; x + 1 < kWidth; ++x) {
            bool interior = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) interior &= aovs.hit[size_t(y + dy) * kWidth + x + dx] != 0;
            if (!interior) continue;
            const glm::vec4 a = actual.at(x, y), e = expected.at(x, y);
            compared++;
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                ok &= std::abs(a[c] - e[c]) <= 0.02f * std::abs(e[c]) + 2e-3f;
                brightest = std::max(brightest, double(e[c]));
            }
            close += ok;
        }
    ASSERT_GT(compared, uint64_t(kWidth) * kHeight / 2);
    EXPECT_GT(brightest, 0.3) << "the lights should light the scene";
    EXPECT_GE(double(close) / double(compared), 0.99) << close << " of " << compared << " pixels within 2 %";
}

} // namespace
} // namespace penumbra
