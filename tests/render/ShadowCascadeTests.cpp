// SPDX-License-Identifier: MIT
// Cascaded shadow maps: split depths against the practical split scheme's closed form (values
// worked by hand), every point of the view lies inside the tile of the cascade it is looked up in
// (and of the next one within the blend band), snapping moves tiles by whole texels of a grid fixed
// in the world, and on the GPU: with snapping the shadow term is bit-identical when only the
// cascades' fit moves by a fraction of a texel (and it is not without snapping), four cascades
// are validation clean in every light pipeline and the water and agree with one map on a small
// scene. One cascade keeping today's images is the golden-image tests' job (GoldenImageTests).
#include "penumbra/hierarchy/Primitives.h"
#include "render/ShadowCascades.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>

namespace penumbra {
namespace {

TEST(CascadeSplits, MatchThePracticalSplitSchemesClosedForm) {
    // near 0.1, far 1000, 4 cascades: log splits 0.1 * 10^4^(i/4) = 1, 10, 100; uniform
    // 0.1 + 999.9 i / 4 = 250.075, 500.05, 750.025; lambda 0.5 their mean.
    const auto logarithmic = cascadeSplits(0.1f, 1000.0f, 4, 1.0f);
    const auto uniform = cascadeSplits(0.1f, 1000.0f, 4, 0.0f);
    const auto practical = cascadeSplits(0.1f, 1000.0f, 4, 0.5f);
    const float logExpected[5] = {0.1f, 1.0f, 10.0f, 100.0f, 1000.0f};
    const float uniExpected[5] = {0.1f, 250.075f, 500.05f, 750.025f, 1000.0f};
    const float midExpected[5] = {0.1f, 125.5375f, 255.025f, 425.0125f, 1000.0f};
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(logarithmic[i], logExpected[i], 1e-5f * logExpected[i]) << i;
        EXPECT_NEAR(uniform[i], uniExpected[i], 1e-5f * uniExpected[i]) << i;
        EXPECT_NEAR(practical[i], midExpected[i], 1e-5f * midExpected[i]) << i;
    }
    const auto two = cascadeSplits(1.0f, 100.0f, 2, 1.0f);
    EXPECT_NEAR(two[1], 10.0f, 1e-4f);
    EXPECT_FLOAT_EQ(two[2], 100.0f);
}

// A camera in a 400-unit square scene looking across it under a 35-degree sun.
struct FitCase {
    SceneView view;
    ShadowPass::LightFit base;
    ShadowSettings settings;
    static constexpr uint32_t kResolution = 512;
    static constexpr float kMargin = 4.0f;
    FitCase(glm::vec3 eye, glm::vec3 target, int cascades, bool snap) {
        view.cameraPosition = eye;
        view.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
        view.proj = glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.1f, 600.0f);
        view.proj[1][1] *= -1.0f;
        view.nearPlane = 0.1f;
        view.farPlane = 600.0f;
        view.boundsMin = {-200, -1, -200};
        view.boundsMax = {200, 60, 200};
        view.sunDirection = glm::normalize(glm::vec3(0.5f, 0.7f, 0.3f));
        base = ShadowPass::fitLight(view.sunDirection, view.boundsMin, view.boundsMax);
        settings.cascades = cascades;
        settings.cascadeSnap = snap;
    }
    CascadeSet fit() const { return fitCascades(base, view, settings, kResolution, kMargin); }
};

TEST(CascadeFit, TheCascadeAPointFallsInCoversIt) {
    for (int count = 2; count <= 4; ++count) {
        const FitCase f({10, 1.7f, 30}, {-20, 0, -60}, count, true);
        const CascadeSet set = f.fit();
        ASSERT_EQ(set.count, count);
        const glm::mat4 invViewProj = glm::inverse(f.view.proj * f.view.view);
        const glm::mat4 base = f.base.viewProj;
        const float inner = 1.0f - 2.0f * FitCase::kMargin / float(FitCase::kResolution);
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f), t(0.0f, 1.0f);
        int checked = 0;
        for (int k = 0; k < 4000; ++k) {
            // A point of the view frustum at view depth d (between near and the last split).
            const float d = f.view.nearPlane * std::pow(set.splits[size_t(count)] / f.view.nearPlane, t(rng));
            const glm::vec4 nearPoint = invViewProj * glm::vec4(u(rng), u(rng), 0.0f, 1.0f);
            const glm::vec3 dir = glm::normalize(glm::vec3(nearPoint) / nearPoint.w - f.view.cameraPosition);
            const glm::vec3 forward = -glm::vec3(glm::transpose(f.view.view)[2]);
            const glm::vec3 p = f.view.cameraPosition + dir * (d / glm::dot(dir, forward));
            // The shader's choice: the first cascade whose split lies beyond d.
            int i = 0;
            for (int c = 0; c < count - 1; ++c)
                if (d > set.splits[size_t(c) + 1]) i = c + 1;
            const float end = set.splits[size_t(i) + 1], start = set.splits[size_t(i)];
            const bool inBand = i + 1 < count && (end - d) < f.settings.cascadeBlend * (end - start);
            for (int c = i; c <= (inBand ? i + 1 : i); ++c) {
                const ShadowCascade& cascade = set.cascades[size_t(c)];
                const glm::dvec4 q = cascade.viewProj * glm::dvec4(glm::dvec3(p), 1.0);
                EXPECT_LE(std::abs(q.x), inner) << "cascade " << c << " of " << count << " at depth " << d;
                EXPECT_LE(std::abs(q.y), inner) << "cascade " << c << " of " << count << " at depth " << d;
                EXPECT_GE(q.z, 0.0);
                EXPECT_LE(q.z, 1.0);
                // The shader's route through the base map reaches the same texel and depth.
                const glm::vec4 b = base * glm::vec4(p, 1.0f);
                const glm::vec3 tile = cascadeTile(c, count);
                const glm::vec2 uv = glm::vec2(b) * glm::vec2(cascade.uv) + glm::vec2(cascade.uv.z, cascade.uv.w);
                const glm::vec2 direct = (glm::vec2(q) * 0.5f + 0.5f) * tile.z + glm::vec2(tile);
                EXPECT_NEAR(uv.x, direct.x, 1e-4f);
                EXPECT_NEAR(uv.y, direct.y, 1e-4f);
                EXPECT_NEAR(b.z * cascade.depth.x + cascade.depth.y, float(q.z), 1e-4f);
                ++checked;
            }
        }
        EXPECT_GT(checked, 4000);
    }
}

// The light-space position of a cascade's tile corner in units of its texels.
glm::dvec2 cornerInTexels(const ShadowCascade& c, const ShadowPass::LightFit& base) {
    const glm::dvec4 corner = glm::inverse(c.viewProj) * glm::dvec4(-1, -1, 0, 1);
    return glm::dvec2(glm::dmat4(base.view) * corner) / c.texelWorld;
}

TEST(CascadeFit, SnappingMovesTilesByWholeTexelsOnly) {
    for (bool snap : {true, false}) {
        FitCase f({10, 1.7f, 30}, {-20, 0, -60}, 4, snap);
        const CascadeSet a = f.fit();
        f.view.cascadeFitShift = {0.37f, 0.0f, -0.21f};
        const CascadeSet b = f.fit();
        double worst = 0.0;
        for (int i = 0; i < 4; ++i) {
            EXPECT_DOUBLE_EQ(a.cascades[size_t(i)].texelWorld, b.cascades[size_t(i)].texelWorld) << "sizes hold still";
            const glm::dvec2 ca = cornerInTexels(a.cascades[size_t(i)], f.base);
            const glm::dvec2 cb = cornerInTexels(b.cascades[size_t(i)], f.base);
            const glm::dvec2 shift = cb - ca;
            worst = std::max({worst, std::abs(shift.x - std::round(shift.x)), std::abs(shift.y - std::round(shift.y))});
        }
        if (snap) EXPECT_LT(worst, 1e-4) << "snapped tiles move by whole texels";
        else EXPECT_GT(worst, 0.01) << "without snapping a camera move shifts the texel grid";
    }
}

class ShadowCascades : public HeadlessRenderTest {
protected:
    // A ground plane with thin posts and boxes under a 35-degree sun, seen from near the ground.
    Entity buildScene(bool water) {
        auto cube = mRender->createMesh(makeCube(1.0f), "cube");
        auto plane = mRender->createMesh(makePlane(120.0f, 120.0f, water ? 32 : 1), "ground");
        EXPECT_TRUE(cube.ok() && plane.ok());
        MaterialHandle groundMaterial = material({0.6f, 0.6f, 0.6f}, 0.2f, 16.0f);
        if (water) {
            MaterialDesc d;
            d.vertexShader = "water.vert";
            d.fragmentShader = "water.frag";
            d.cull = CullMode::None;
            d.vertexLayout = VertexLayout::PositionOnly;
            auto m = mRender->createMaterial(d);
            EXPECT_TRUE(m.ok());
            groundMaterial = *m;
        }
        Entity ground = addObject(*plane, groundMaterial, {0, 0, 0});
        if (water) mScene.get<Render>(ground)->castShadows = false;
        const MaterialHandle red = material({0.8f, 0.2f, 0.1f}, 0.4f, 32.0f);
        if (!water) // posts thinner than one map's texel: the water test compares with one map
            for (int i = 0; i < 12; ++i)
                addObject(*cube, red, {-6.0f + 1.1f * i, 1.0f, -4.0f - 3.0f * i}, {0.15f, 2.0f, 0.15f});
        for (int i = 0; i < 6; ++i) addObject(*cube, red, {8.0f - 7.0f * i, 3.0f, -20.0f - 8.0f * i}, {4.0f, 6.0f, 4.0f});
        // Over the water the sun stands behind the boxes: their shadows fall toward the camera.
        addSun(water ? glm::vec3(0.3f, 0.6f, -0.8f) : glm::vec3(0.6f, 0.7f, 0.35f), glm::vec3(1.0f), 2.0f);
        return addCamera({0.0f, 2.5f, 6.0f}, {-2.0f, 0.0f, -20.0f});
    }
    static RenderSettings cascadeSettings(int cascades, bool snap) {
        RenderSettings s;
        s.sky.enabled = false;
        s.shadow.cacheStatic = false;
        s.shadow.resolution = 256;
        s.shadow.cascades = cascades;
        s.shadow.cascadeSnap = snap;
        s.debugView = int(DebugView::ShadowFactor);
        return s;
    }
    // The shadow term (debug view) with the cascades fitted to a camera `shift` away.
    std::vector<float> shadowTerm(const SceneView& extracted, const RenderSettings& s, glm::vec3 shift) {
        SceneView view = extracted;
        view.cascadeFitShift = shift;
        EXPECT_TRUE(mRender->renderFrame(view, s, {.hdr = true}));
        const ImageF& hdr = mRender->capturedHdr();
        std::vector<float> out;
        for (size_t i = 0; i < hdr.rgba.size(); i += 4) out.push_back(hdr.rgba[i]);
        return out;
    }
};

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
    return n;
}

TEST_F(ShadowCascades, SnappingKeepsTheShadowTermBitIdenticalAcrossSubTexelCameraMoves) {
    createRender(160, 90);
    Entity cam = buildScene(false);
    const SceneView view = renderOnce(cam, cascadeSettings(4, true), {});
    for (bool snap : {true, false}) {
        const RenderSettings s = cascadeSettings(4, snap);
        const std::vector<float> first = shadowTerm(view, s, glm::vec3(0.0f));
        size_t shadowed = 0;
        for (float v : first) shadowed += v < 0.5f;
        ASSERT_GT(shadowed, first.size() / 50) << "the scene must show shadows";
        size_t changed = 0;
        for (glm::vec3 shift : {glm::vec3(0.003f, 0, 0), glm::vec3(0.011f, 0, -0.007f), glm::vec3(-0.004f, 0.002f, 0.009f)})
            changed += differing(first, shadowTerm(view, s, shift));
        if (snap) EXPECT_EQ(changed, 0u) << "snapped cascades must not shimmer";
        else EXPECT_GT(changed, 0u) << "unsnapped cascades shimmer (else the test above could not fail)";
    }
}

// Each cascade draws only the casters that can shade receivers of its slice: the same image.
TEST_F(ShadowCascades, CasterCullingPerCascadeKeepsTheImage) {
    createRender(128, 72);
    Entity cam = buildScene(false);
    RenderSettings culled = cascadeSettings(4, true);
    const SceneView view = renderOnce(cam, culled, {});
    const std::vector<float> a = shadowTerm(view, culled, glm::vec3(0.0f));
    EXPECT_GT(mRender->stats().passDraws[size_t(PassId::Shadow)].culled, 0u) << "the scene must let some casters be culled";
    RenderSettings all = culled;
    all.shadow.casterCulling = false;
    EXPECT_EQ(differing(a, shadowTerm(view, all, glm::vec3(0.0f))), 0u);
}

TEST_F(ShadowCascades, FourCascadesInEveryLightPipelineAgreeWithOneMap) {
    createRender(128, 72);
    Entity cam = buildScene(false);
    RenderSettings one = cascadeSettings(1, true);
    one.shadow.resolution = 1024;
    const SceneView view = renderOnce(cam, one, {});
    const std::vector<float> a = shadowTerm(view, one, glm::vec3(0.0f));
    for (int pipeline = 1; pipeline <= 4; ++pipeline)
        for (int deferredShading : {0, 1}) {
            if (deferredShading == 1 && pipeline != 3) continue;
            RenderSettings four = cascadeSettings(4, true);
            four.lighting.pipeline = pipeline;
            four.lighting.deferredShading = deferredShading;
            four.shadow.resolution = 512;
            const std::vector<float> b = shadowTerm(view, four, glm::vec3(0.0f));
            double diff = 0.0;
            size_t shadowed = 0;
            for (size_t i = 0; i < a.size(); ++i) {
                diff += std::abs(double(a[i]) - double(b[i]));
                shadowed += b[i] < 0.5f;
            }
            EXPECT_GT(shadowed, a.size() / 50) << "pipeline " << pipeline;
            EXPECT_LT(diff / double(a.size()), 0.03) << "pipeline " << pipeline << " deferred " << deferredShading;
        }
}

TEST_F(ShadowCascades, TheWaterTakesCascadedShadows) {
    createRender(128, 72);
    Entity cam = buildScene(true);
    RenderSettings one = cascadeSettings(1, true), four = cascadeSettings(4, true);
    one.debugView = four.debugView = int(DebugView::None);
    one.shadow.resolution = four.shadow.resolution = 1024;
    const SceneView view = renderOnce(cam, one, {});
    const std::vector<float> a = shadowTerm(view, one, glm::vec3(0.0f));
    const std::vector<float> b = shadowTerm(view, four, glm::vec3(0.0f));
    RenderSettings none = one;
    none.shadow.enabled = false;
    const std::vector<float> lit = shadowTerm(view, none, glm::vec3(0.0f));
    double cascadeToOne = 0.0, litToOne = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        cascadeToOne += std::abs(double(a[i]) - double(b[i]));
        litToOne += std::abs(double(a[i]) - double(lit[i]));
    }
    EXPECT_GT(litToOne, 0.0) << "the water must be shadowed";
    EXPECT_LT(cascadeToOne, 0.5 * litToOne) << "the cascades shadow the water where one map does";
}

} // namespace
} // namespace penumbra
