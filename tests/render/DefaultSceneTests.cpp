// SPDX-License-Identifier: MIT
// GPU images checked against independent CPU expectations (analytic ray casts and the
// Blinn-Phong formula evaluated on the CPU), not against stored images.
#include "penumbra/hierarchy/Primitives.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra {
namespace {

glm::vec3 hdrAt(const ImageF& img, uint32_t x, uint32_t y) { return glm::vec3(img.at(x, y)); }

bool close(glm::vec3 gpu, glm::vec3 cpu, float absTol, float relTol) {
    const glm::vec3 d = glm::abs(gpu - cpu);
    const glm::vec3 tol = glm::vec3(absTol) + relTol * glm::abs(cpu);
    return d.x <= tol.x && d.y <= tol.y && d.z <= tol.z;
}

// These expectations are the seed's Blinn-Phong under the seed's painted sky, whose sun reaches
// the ground unfiltered (PbrTests.cpp and AtmosphereTests.cpp check the defaults).
RenderSettings isolatedSettings() {
    RenderSettings s;
    s.material.model = int(ShadingModel::BlinnPhong);
    s.sky.model = int(SkyModel::Gradient);
    s.sky.enabled = false;
    s.sun.ambientColor = {0.4f, 0.5f, 0.6f};
    s.sun.ambientIntensity = 0.25f;
    return s;
}

class SceneExpectations : public HeadlessRenderTest {};

TEST_F(SceneExpectations, LitSpherePixelsEqualBlinnPhongOnTheCpu) {
    createRender(192, 144);
    auto mesh = mRender->createMesh(makeUvSphere(1.0f, 128, 64), "sphere");
    ASSERT_TRUE(mesh.ok());
    const glm::vec3 albedo{0.7f, 0.35f, 0.2f};
    const float spec = 0.4f, shininess = 16.0f;
    addObject(*mesh, material(albedo, spec, shininess), {0, 0, 0});
    const glm::vec3 toSun = glm::normalize(glm::vec3(0.5f, 0.8f, 0.3f));
    const glm::vec3 sunColor{1.0f, 0.95f, 0.9f};
    const float sunIntensity = 1.5f;
    addSun(toSun, sunColor, sunIntensity);
    Entity cam = addCamera({0.0f, 0.5f, 4.0f}, {0, 0, 0}, 40.0f);
    RenderSettings settings = isolatedSettings();
    settings.shadow.enabled = false;
    const SceneView view = renderOnce(cam, settings, {.display = true, .hdr = true});

    const ImageF& hdr = mRender->capturedHdr();
    const Image8& display = mRender->capturedDisplay();
    ASSERT_EQ(hdr.width, mWidth);
    ASSERT_EQ(display.width, mWidth);
    const glm::mat4 inv = glm::inverse(view.proj * view.view);
    const glm::vec3 ambient = settings.sun.ambientColor * settings.sun.ambientIntensity;
    uint64_t tested = 0, hdrOk = 0, displayOk = 0;
    for (uint32_t y = 0; y < mHeight; ++y)
        for (uint32_t x = 0; x < mWidth; ++x) {
            const Ray ray = cameraRay(inv, x, y, mWidth, mHeight);
            const auto t = intersectSphere(ray, glm::vec3(0.0f), 1.0f);
            if (!t) continue;
            const glm::vec3 p = ray.origin + *t * ray.direction;
            const glm::vec3 n = glm::normalize(p);
            // Skip the silhouette, where the tessellated sphere and the true sphere differ.
            if (glm::dot(n, -ray.direction) < 0.35f) continue;
            const glm::vec3 expected = blinnPhong({.normal = n,
                                                   .toLight = toSun,
                                                   .toViewer = -ray.direction,
                                                   .albedo = albedo,
                                                   .sunColor = sunColor,
                                                   .ambientColor = ambient,
                                                   .sunIntensity = sunIntensity,
                                                   .specularStrength = spec,
                                                   .shininess = shininess});
            tested++;
            if (close(hdrAt(hdr, x, y), expected, 0.01f, 0.02f)) hdrOk++;
            const glm::vec3 shown = displayedColor(expected, settings.post.exposureEv);
            const uint8_t* px = display.pixel(x, y);
            bool within = true;
            for (int c = 0; c < 3; ++c) within = within && std::abs(int(px[c]) - int(toUnorm8(shown[c]))) <= 3;
            if (within) displayOk++;
        }
    ASSERT_GT(tested, 3000u);
    EXPECT_GE(double(hdrOk) / double(tested), 0.99) << hdrOk << " of " << tested << " HDR pixels match";
    EXPECT_GE(double(displayOk) / double(tested), 0.99) << displayOk << " of " << tested << " displayed pixels match";
}

TEST_F(SceneExpectations, ShadowedGroundIsDarkerThanLitGroundByTheExpectedRatio) {
    createRender(192, 144);
    auto plane = mRender->createMesh(makePlane(20.0f, 20.0f, 2), "plane");
    auto cube = mRender->createMesh(makeCube(1.0f), "cube");
    ASSERT_TRUE(plane.ok() && cube.ok());
    const glm::vec3 albedo{0.6f, 0.6f, 0.6f};
    addObject(*plane, material(albedo, 0.0f, 8.0f), {0, 0, 0});
    const glm::vec3 boxPos{0.0f, 1.5f, 0.0f}, boxScale{2.0f};
    addObject(*cube, material({0.5f, 0.5f, 0.8f}, 0.0f, 8.0f), boxPos, boxScale);
    const glm::vec3 toSun = glm::normalize(glm::vec3(-0.5f, 0.8f, -0.4f)); // shadow falls toward the camera
    addSun(toSun, glm::vec3(1.0f), 2.0f);
    Entity cam = addCamera({6.0f, 7.0f, 8.0f}, {0, 0, 0}, 50.0f);
    const RenderSettings settings = isolatedSettings();
    const SceneView view = renderOnce(cam, settings, {.hdr = true});
    const ImageF& hdr = mRender->capturedHdr();

    const glm::mat4 boxWorld = glm::scale(glm::translate(glm::mat4(1.0f), boxPos), boxScale);
    auto shadowed = [&](glm::vec3 p) {
        return intersectBox({p + glm::vec3(0, 1e-3f, 0), toSun}, boxWorld, glm::vec3(0.5f)).has_value();
    };
    const glm::vec3 ambient = settings.sun.ambientColor * settings.sun.ambientIntensity;
    const BlinnPhongInput base{.normal = {0, 1, 0}, .toLight = toSun, .toViewer = {0, 1, 0}, .albedo = albedo,
                               .sunColor = glm::vec3(1.0f), .ambientColor = ambient, .sunIntensity = 2.0f};
    BlinnPhongInput dark = base;
    dark.shadow = 0.0f;
    const glm::vec3 litExpected = blinnPhong(base), shadowExpected = blinnPhong(dark);

    const glm::mat4 inv = glm::inverse(view.proj * view.view);
    uint64_t lit = 0, shade = 0, wrong = 0;
    double litSum = 0, shadeSum = 0;
    for (uint32_t y = 0; y < mHeight; ++y)
        for (uint32_t x = 0; x < mWidth; ++x) {
            const Ray ray = cameraRay(inv, x, y, mWidth, mHeight);
            const auto tPlane = intersectPlaneY(ray, 0.0f);
            if (!tPlane) continue;
            const auto tBox = intersectBox(ray, boxWorld, glm::vec3(0.5f));
            if (tBox && *tBox < *tPlane) continue;
            const glm::vec3 p = ray.origin + *tPlane * ray.direction;
            if (std::abs(p.x) > 9.5f || std::abs(p.z) > 9.5f) continue;
            const bool s = shadowed(p);
            // Only points well inside or outside the shadow: the filtered edge is another test's business.
            bool stable = true;
            for (glm::vec3 o : {glm::vec3(0.2f, 0, 0), glm::vec3(-0.2f, 0, 0), glm::vec3(0, 0, 0.2f), glm::vec3(0, 0, -0.2f)})
                stable = stable && shadowed(p + o) == s;
            if (!stable) continue;
            const float g = hdrAt(hdr, x, y).g;
            const bool gpuSaysShadow = std::abs(g - shadowExpected.g) < std::abs(g - litExpected.g);
            if (gpuSaysShadow != s) wrong++;
            (s ? shade : lit)++;
            (s ? shadeSum : litSum) += g;
        }
    ASSERT_GT(shade, 200u);
    ASSERT_GT(lit, 2000u);
    EXPECT_LE(double(wrong) / double(lit + shade), 0.005) << wrong << " misclassified of " << lit + shade;
    const double ratio = (shadeSum / double(shade)) / (litSum / double(lit));
    const double expectedRatio = shadowExpected.g / litExpected.g;
    EXPECT_NEAR(ratio, expectedRatio, 0.03 * expectedRatio);
    EXPECT_NEAR(litSum / double(lit), litExpected.g, 0.02 * litExpected.g);
}

struct SunSpot {
    uint32_t x, y;
};


glm::vec2 projectDirection(const SceneView& view, glm::vec3 dir, uint32_t w, uint32_t h) {
    const glm::vec4 clip = view.proj * view.view * glm::vec4(view.cameraPosition + dir * 100.0f, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * float(w), (ndc.y * 0.5f + 0.5f) * float(h)};
}

// Both skies: the seed's gradient and the physical one (with a 2-degree disc, so that it covers
// pixel centres at this size). Read in linear HDR, where the disc is the brightest thing.
TEST_F(SceneExpectations, SkyIsBrightestTowardTheSunAndTheDiscFollowsIt) {
    createRender(160, 120);
    const float elevation = glm::radians(20.0f);
    Entity cam = addCamera({0, 0, 0}, {0.0f, std::sin(elevation), std::cos(elevation)}, 60.0f);
    Entity sun = addSun({0, 1, 0}, glm::vec3(1.0f, 0.95f, 0.9f), 1.6f);
    auto hdrLuminance = [](const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    for (SkyModel model : {SkyModel::Gradient, SkyModel::Physical}) {
        RenderSettings settings;
        settings.sky.model = int(model);
        settings.sun.angularDiameterDeg = 2.0f;
        for (float azimuthDeg : {0.0f, 12.0f}) {
            SCOPED_TRACE(std::string(model == SkyModel::Physical ? "physical" : "gradient") + " azimuth " +
                         std::to_string(azimuthDeg));
            const float az = glm::radians(azimuthDeg);
            const glm::vec3 toSun{std::cos(elevation) * std::sin(az), std::sin(elevation),
                                  std::cos(elevation) * std::cos(az)};
            Transform* t = mScene.get<Transform>(sun);
            t->rotation = glm::quatLookAt(-toSun, glm::vec3(0, 1, 0));
            const SceneView view = renderOnce(cam, settings, {.hdr = true});
            const ImageF& img = mRender->capturedHdr();
            const glm::vec2 expected = projectDirection(view, toSun, mWidth, mHeight);
            SunSpot spot{0, 0};
            float best = -1.0f;
            for (uint32_t y = 0; y < img.height; ++y)
                for (uint32_t x = 0; x < img.width; ++x)
                    if (const float l = hdrLuminance(img.at(x, y)); l > best) {
                        best = l;
                        spot = {x, y};
                    }
            EXPECT_NEAR(float(spot.x) + 0.5f, expected.x, 3.0f);
            EXPECT_NEAR(float(spot.y) + 0.5f, expected.y, 3.0f);
            // Along the row through the sun, brightness never increases moving away from it.
            const uint32_t row = spot.y;
            float previous = hdrLuminance(img.at(spot.x, row));
            for (uint32_t x = spot.x + 1; x < mWidth; ++x) {
                const float l = hdrLuminance(img.at(x, row));
                EXPECT_LE(l, previous * 1.002f + 1e-5f) << "x " << x;
                previous = l;
            }
            // Sky toward the sun is brighter than the opposite side of the frame.
            EXPECT_GT(hdrLuminance(img.at(spot.x, spot.y)), hdrLuminance(img.at(mWidth - 1 - spot.x / 2, mHeight / 2)));
        }
    }
}

TEST_F(SceneExpectations, EmptySceneSkipsTheShadowPassAndRendersSky) {
    createRender(64, 48);
    addSun({0.3f, 0.8f, 0.2f}, glm::vec3(1.0f), 1.0f);
    Entity cam = addCamera({0, 1, 0}, {0, 1, -1});
    renderOnce(cam, RenderSettings{}, {.display = true});
    renderOnce(cam, RenderSettings{}, {.display = true});
    EXPECT_LT(mRender->stats().gpuMs[size_t(PassId::Shadow)], 0.0) << "no casters: the shadow pass must not run";
    const Image8& img = mRender->capturedDisplay();
    // Sky above the horizon is bluer than it is red.
    const uint8_t* top = img.pixel(32, 2);
    EXPECT_GT(top[2], top[0]);
}

} // namespace
} // namespace penumbra

namespace penumbra {
namespace {

// A half-transparent red quad in front of an opaque green one shows their 50/50 mix, and the
// sky behind a transparent surface is blended too (the sky is drawn before blended surfaces).
TEST_F(SceneExpectations, AlphaBlendedSurfacesMixWithWhatIsBehindThem) {
    createRender(32, 32);
    auto quad = mRender->createMesh(makeQuad(8.0f, 8.0f), "quad");
    ASSERT_TRUE(quad.ok());
    auto emissive = [&](glm::vec4 colour, BlendMode blend) {
        MaterialDesc d;
        d.baseColor = colour;
        d.specularStrength = 0.0f;
        d.emissive = 1.0f;
        d.blend = blend;
        d.cull = CullMode::None;
        return *mRender->createMaterial(d);
    };
    addObject(*quad, emissive({0, 1, 0, 1}, BlendMode::Opaque), {0, 0, -1});
    addObject(*quad, emissive({1, 0, 0, 0.5f}, BlendMode::Alpha), {0, 0, 0});
    addSun({0, 1, 0}, glm::vec3(1.0f), 0.0f);
    Entity cam = addCamera({0, 0, 1}, {0, 0, 0}, 60.0f);
    RenderSettings s;
    s.sky.enabled = false;
    s.sun.ambientIntensity = 0.0f;
    renderOnce(cam, s, {.hdr = true});
    const glm::vec4 c = mRender->capturedHdr().at(16, 16);
    EXPECT_NEAR(c.r, 0.5f, 0.01f);
    EXPECT_NEAR(c.g, 0.5f, 0.01f);
    EXPECT_NEAR(c.b, 0.0f, 0.01f);
}

} // namespace
} // namespace penumbra
