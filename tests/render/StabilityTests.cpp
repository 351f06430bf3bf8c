// SPDX-License-Identifier: MIT
// Where shadow mapping is known to fail: grazing and overhead suns, a sun below the horizon,
// light parallel to the light-view up vector, a scene 10^5 and 10^6 units from the origin. Each
// case asserts a bound on its metric.
#include "penumbra/hierarchy/Primitives.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace penumbra {
namespace {

glm::vec3 sunFrom(float azimuthDeg, float elevationDeg) {
    const float az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

class Stability : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(160, 120);
        auto plane = mRender->createMesh(makePlane(60.0f, 60.0f, 1), "ground");
        auto cube = mRender->createMesh(makeCube(2.0f), "box");
        ASSERT_TRUE(plane.ok() && cube.ok());
        mPlane = *plane;
        mCube = *cube;
        mMaterial = material({0.5f, 0.5f, 0.5f}, 0.0f, 8.0f);
        addObject(mPlane, mMaterial, {0, 0, 0});
        mSun = addSun({0, 1, 0}, glm::vec3(1.0f), 1.5f);
        mCamera = addCamera({0, 4, 10}, {0, 0, -6}, 60.0f);
    }
    void aim(glm::vec3 toSun) {
        const glm::vec3 up = std::abs(toSun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        mScene.get<Transform>(mSun)->rotation = glm::quatLookAt(-glm::normalize(toSun), up);
    }
    // Shadow factors of the visible ground, rendered with the shadow-factor debug view.
    std::vector<float> groundShadow(const RenderSettings& base) {
        RenderSettings s = base;
        s.debugView = int(DebugView::ShadowFactor);
        s.sky.enabled = false;
        const SceneView view = renderOnce(mCamera, s, {.hdr = true});
        const ImageF& hdr = mRender->capturedHdr();
        const glm::mat4 inv = glm::inverse(view.proj * view.view);
        std::vector<float> out;
        for (uint32_t y = 0; y < mHeight; ++y)
            for (uint32_t x = 0; x < mWidth; ++x) {
                const Ray r = cameraRay(inv, x, y, mWidth, mHeight);
                const auto t = intersectPlaneY(r, 0.0f);
                if (!t) continue;
                const glm::vec3 p = r.origin + *t * r.direction;
                if (std::abs(p.x) < 28.0f && std::abs(p.z) < 28.0f) out.push_back(hdr.at(x, y).r);
            }
        return out;
    }
    static bool allFinite(const ImageF& img) {
        for (float v : img.rgba)
            if (!std::isfinite(v)) return false;
        return true;
    }
    MeshHandle mPlane, mCube;
    MaterialHandle mMaterial;
    Entity mSun, mCamera;
};

// Acne: ground that nothing occludes must stay lit at grazing suns, with the default biases.
TEST_F(Stability, NoAcneOnOpenGroundFromGrazingToOverheadSun) {
    for (float elevation : {1.0f, 5.0f, 15.0f, 45.0f, 90.0f}) {
        aim(sunFrom(30.0f, elevation));
        const std::vector<float> f = groundShadow(RenderSettings{});
        ASSERT_GT(f.size(), 5000u);
        size_t dark = 0;
        for (float v : f) dark += v < 0.5f ? 1 : 0;
        EXPECT_LE(double(dark) / double(f.size()), 0.005) << "elevation " << elevation << ": " << dark << " of "
                                                            << f.size() << " ground pixels falsely shadowed";
    }
}

// An overhead sun is parallel to the usual light-view up vector (a singular lookAt): the map must
// stay valid. Straight down, a box shadows only its own footprint, hidden under it, so all
// visible ground stays lit and every pixel finite.
TEST_F(Stability, OverheadSunParallelToUpGivesAValidShadowMap) {
    addObject(mCube, mMaterial, {0, 1, 0});
    aim({0.0f, 1.0f, 0.0f});
    const std::vector<float> f = groundShadow(RenderSettings{});
    EXPECT_TRUE(allFinite(mRender->capturedHdr()));
    size_t lit = 0;
    for (float v : f) lit += v > 0.5f ? 1 : 0;
    EXPECT_GE(double(lit) / double(f.size()), 0.99);
}

// Below the horizon the sun lights nothing from above: the ground shows ambient light only and
// the sky's sun disc and glow are gone.
TEST_F(Stability, SunBelowTheHorizonLeavesOnlyAmbientLight) {
    RenderSettings s;
    s.material.model = int(ShadingModel::BlinnPhong); // ambient * albedo, exactly
    s.sky.enabled = false;
    aim(sunFrom(30.0f, -10.0f));
    renderOnce(mCamera, s, {.hdr = true});
    const ImageF& hdr = mRender->capturedHdr();
    ASSERT_TRUE(allFinite(hdr));
    const glm::vec3 ambient = s.sun.ambientColor * s.sun.ambientIntensity * 0.5f; // albedo 0.5
    const glm::vec3 centre = glm::vec3(hdr.at(mWidth / 2, mHeight * 3 / 4));
    EXPECT_NEAR(centre.r, ambient.r, 1e-3f);
    EXPECT_NEAR(centre.b, ambient.b, 1e-3f);
    // The sky toward a sunken sun keeps no disc: no pixel brighter than the horizon gradient.
    s.sky.enabled = true;
    Entity skyCam = addCamera({0, 1, 0}, glm::vec3(0, 1, 0) + sunFrom(30.0f, 0.0f), 60.0f);
    renderOnce(skyCam, s, {.hdr = true});
    float brightest = 0.0f;
    for (size_t i = 0; i < mRender->capturedHdr().rgba.size(); i += 4)
        brightest = std::max(brightest, mRender->capturedHdr().rgba[i]);
    EXPECT_LT(brightest, 1.5f) << "a sun disc (radiance ~" << 1.5f * s.sky.sunDiscScale << ") is visible";
}

// A wall facing a sun just below the horizon: lit while the sun is up, ambient only once it has
// set (direct light fades with the sun's disc, SceneView::sunAboveHorizon), and with no direct
// light the shadow map is not rendered at all.
TEST_F(Stability, SunBelowTheHorizonLightsNoWallAndSkipsTheShadowMap) {
    addObject(mCube, mMaterial, {0, 1, 0}); // its +Z face looks at the camera
    RenderSettings s;
    // A constant ambient: the sky's own light (IBL) differs between -4 and -60 degrees.
    s.ibl.enabled = false;
    s.sky.enabled = false;
    s.shadow.cacheStatic = false;
    auto wall = [&](float elevationDeg) {
        aim(sunFrom(0.0f, elevationDeg));
        const SceneView view = renderOnce(mCamera, s, {.hdr = true});
        const glm::vec4 clip = view.proj * view.view * glm::vec4(0.0f, 1.0f, 1.0f, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return glm::vec3(mRender->capturedHdr().at(uint32_t((ndc.x * 0.5f + 0.5f) * float(mWidth)),
                                                    uint32_t((ndc.y * 0.5f + 0.5f) * float(mHeight))));
    };
    // What the wall reflects of the ambient light alone (any material model): the sun far below.
    const glm::vec3 ambient = wall(-60.0f);
    const uint64_t before = mRender->stats().shadowRenders;
    EXPECT_GT(wall(3.0f).r, 2.0f * ambient.r) << "a sun 3 degrees up lights the wall facing it";
    EXPECT_EQ(mRender->stats().shadowRenders, before + 1);
    const glm::vec3 set = wall(-4.0f);
    EXPECT_NEAR(set.r, ambient.r, 1e-3f);
    EXPECT_NEAR(set.b, ambient.b, 1e-3f);
    EXPECT_EQ(mRender->stats().shadowRenders, before + 1) << "no direct sunlight, yet the shadow map was rendered";
}

// Degenerate bounds: a single caster with zero extent (all vertices at one point).
TEST_F(Stability, ZeroSizeBoundsDoNotBreakTheShadowFit) {
    MeshData point = makeCube(1.0f);
    for (Vertex& v : point.vertices) v.position = glm::vec3(0.0f);
    auto mesh = mRender->createMesh(point, "point");
    ASSERT_TRUE(mesh.ok());
    HierarchyContext& s = mScene;
    s.destroyEntity(mSun);
    Entity lonely = addObject(*mesh, mMaterial, {3, 0, 3});
    (void)lonely;
    mSun = addSun(sunFrom(0.0f, 50.0f), glm::vec3(1.0f), 1.0f);
    renderOnce(mCamera, RenderSettings{}, {.hdr = true});
    EXPECT_TRUE(allFinite(mRender->capturedHdr()));
}

// 10^5 and 10^6 units from the origin the scene must look as it does at the origin: the GPU
// draws it camera-relative (CameraRelative.h). Everything, camera included, moves by the same
// offset (exact in float: every coordinate stays a multiple of 1/16), so only the renderer's own
// precision can tell the images apart. Drawn in world coordinates instead, 10^6 flips 2 % of the
// pixels' lit state and changes 3.6 % of them by more than 1 %; 10^5 stays within these bounds
// either way (what is left comes from the shadow map's fit, made in world space so that it does
// not shimmer when the camera moves).
TEST_F(Stability, FarFromTheOriginShadowsAndShadingMatchTheOrigin) {
    addObject(mCube, mMaterial, {0, 1, 0});
    addObject(mCube, mMaterial, {-3, 0.5f, -4}, glm::vec3(0.5f, 0.5f, 3.0f));
    aim(sunFrom(30.0f, 35.0f));
    RenderSettings s;
    s.sky.enabled = false;
    RenderSettings shadowView = s;
    shadowView.debugView = int(DebugView::ShadowFactor);
    auto render = [&](const RenderSettings& settings) {
        renderOnce(mCamera, settings, {.hdr = true});
        return mRender->capturedHdr();
    };
    const ImageF nearHdr = render(s), nearShadow = render(shadowView);
    glm::vec3 placed{0.0f};
    for (float distance : {1.0e5f, 1.0e6f}) {
        const glm::vec3 offset{distance, 0.0f, -distance};
        mScene.each<Transform>([&](Entity e, Transform& t) {
            if (e != mSun) t.position += offset - placed;
        });
        placed = offset;
        const ImageF farHdr = render(s), farShadow = render(shadowView);
        const double pixels = double(nearHdr.rgba.size() / 4);
        // Shadow factors, pixel for pixel (the background reads 0 in both).
        size_t flipped = 0, off = 0;
        for (size_t i = 0; i < nearShadow.rgba.size(); i += 4) flipped += (nearShadow.rgba[i] < 0.5f) != (farShadow.rgba[i] < 0.5f);
        for (size_t i = 0; i < nearHdr.rgba.size(); i += 4)
            for (size_t c = 0; c < 3; ++c)
                if (std::abs(nearHdr.rgba[i + c] - farHdr.rgba[i + c]) > 0.01f * std::max(nearHdr.rgba[i + c], 0.05f)) {
                    ++off;
                    break;
                }
        EXPECT_LE(double(flipped) / pixels, 0.005) << distance << ": " << flipped << " pixels changed lit state";
        EXPECT_LE(double(off) / pixels, 0.015) << distance << ": " << off << " pixels differ by more than 1 %";
    }
}

} // namespace
} // namespace penumbra
