// SPDX-License-Identifier: MIT
// The path tracer against closed forms and an independent intersector, never against itself
// (except for determinism). Small images, few samples, at most two threads.
#include "reference/PathTracer.h"

#include "penumbra/hierarchy/Primitives.h"
#include "reference/AnalyticScenes.h"
#include "reference/Bvh.h"
#include "reference/ReferenceLighting.h"
#include "reference/ReferenceRenderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace penumbra {
namespace {

constexpr uint32_t kThreads = 2;

ReferenceMaterial diffuse(glm::vec3 albedo) {
    ReferenceMaterial m;
    m.albedo = albedo;
    m.specular = 0.0f;
    return m;
}

std::unique_ptr<PathTracer> makeTracer(const ReferenceScene& scene) {
    Result<std::unique_ptr<PathTracer>> tracer = PathTracer::create(scene, kThreads);
    EXPECT_TRUE(tracer) << (tracer ? std::string() : tracer.error().message);
    return tracer ? std::move(tracer.value()) : nullptr;
}

PathTracerOptions options(uint32_t w, uint32_t h, uint32_t spp) {
    PathTracerOptions o;
    o.width = w;
    o.height = h;
    o.samplesPerPixel = spp;
    o.threads = kThreads;
    return o;
}

// Pixels wholly on a surface agree with `expected` within 4 standard errors (plus float rounding).
void expectUniformRadiance(const PathTracedImage& image, glm::vec3 expected, int minimumPixels) {
    int compared = 0;
    double worst = 0.0;
    for (uint32_t y = 0; y < image.mean.height; ++y)
        for (uint32_t x = 0; x < image.mean.width; ++x) {
            const glm::vec4 m = image.mean.at(x, y), se = image.standardError.at(x, y);
            if (m.a != 1.0f) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) {
                const double tolerance = 4.0 * se[c] + 1e-4 * expected[c];
                worst = std::max(worst, std::abs(m[c] - expected[c]) / tolerance);
            }
        }
    std::printf("compared %d pixels, worst |error| / tolerance %.3g\n", compared, worst);
    EXPECT_GE(compared, minimumPixels);
    EXPECT_LE(worst, 1.0);
}

TEST(PathTracerTest, WhiteFurnaceSphereReflectsAlbedoTimesSky) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    scene.ambient = {1.0f, 0.8f, 0.5f};
    const glm::vec3 albedo(0.3f, 0.6f, 0.9f);
    scene.spheres.push_back({{0.0f, 0.0f, 0.0f}, 1.0f, diffuse(albedo), true});
    analytic::setCamera(scene, {0.0f, 0.5f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 1.0f);
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    const PathTracedImage image = tracer->render(options(32, 32, 16));
    expectUniformRadiance(image, albedo * scene.ambient, 300);
    EXPECT_EQ(glm::vec3(image.mean.at(0, 0)), scene.ambient); // the sky itself
    EXPECT_EQ(image.invalidSamples, 0u);
}

TEST(PathTracerTest, InfinitePlaneUnderUniformSkyReflectsAlbedoTimesSky) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    const glm::vec3 albedo(0.5f, 0.25f, 0.75f), sky(0.9f, 1.1f, 1.3f);
    scene.planes.push_back({0.0f, diffuse(albedo), true});
    analytic::setCamera(scene, {0.0f, 2.0f, 0.0f}, {0.0f, 0.0f, -5.0f}, 60.0f, 1.5f);
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(48, 32, 8);
    o.sky = [sky](glm::vec3) { return sky; };
    expectUniformRadiance(tracer->render(o), albedo * sky, 500);
}

// Ground radiance under a sphere's shadow from a 5 degree sun: the 10%-90% width of the
// transition equals the one geometry gives, the cosine-weighted fraction of the sun's cone whose
// rays from the ground point miss the sphere (integrated on a fine polar grid of the cone).
// A sphere of radius 1 at height 3 over a diffuse plane under a 5-degree sun from 45 degrees in
// +X; a camera straight down at the far edge of its shadow (x = -3 - sqrt 2), 160 x 4 pixels
// over 2 m, the sphere out of view.
struct SphereShadowScene {
    static constexpr float kDiameterDeg = 5.0f;
    static constexpr uint32_t kWidth = 160, kHeight = 4;
    static constexpr double kHalfWidth = 1.0;
    const glm::dvec3 centre{0.0, 3.0, 0.0};
    const double radius = 1.0;
    const glm::vec3 albedo{0.5f};
    ReferenceScene scene;

    SphereShadowScene() {
        scene.sun.toSun = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
        scene.sun.angularDiameterDeg = kDiameterDeg;
        scene.ambient = glm::vec3(0.0f);
        scene.planes.push_back({0.0f, diffuse(albedo), true});
        scene.spheres.push_back({glm::vec3(centre), float(radius), diffuse(glm::vec3(0.0f)), true});
        const double edgeX = -3.0 - std::sqrt(2.0), eyeHeight = 10.0;
        const glm::vec3 eye(float(edgeX), float(eyeHeight), 0.0f);
        scene.view = glm::lookAt(eye, eye - glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
        const float fovY = 2.0f * std::atan(float(kHalfWidth * kHeight / kWidth / eyeHeight));
        scene.proj = glm::perspective(fovY, float(kWidth) / float(kHeight), 0.1f, 100.0f);
        scene.proj[1][1] *= -1.0f;
    }
    // The share of the disc seen from ground point p, each direction weighted by its cosine to
    // the ground (what the ground's radiance follows) or not (what sunVisibility counts).
    double expectedVisibility(glm::dvec3 p, bool cosineWeighted) const {
        const glm::dvec3 l = glm::normalize(glm::dvec3(scene.sun.toSun)), up(0.0, 1.0, 0.0);
        const double halfAngle = glm::radians(double(kDiameterDeg)) / 2.0, oneMinusCosMax = 1.0 - std::cos(halfAngle);
        const glm::dvec3 t = glm::normalize(glm::cross(l, glm::dvec3(0.0, 0.0, 1.0))), b = glm::cross(l, t);
        constexpr int kRings = 64, kSectors = 128;
        double lit = 0.0, total = 0.0;
        for (int i = 0; i < kRings; ++i)
            for (int j = 0; j < kSectors; ++j) {
                const double omc = (i + 0.5) / kRings * oneMinusCosMax, phi = (j + 0.5) / kSectors * 2.0 * M_PI;
                const double s = std::sqrt(omc * (2.0 - omc));
                const glm::dvec3 d = s * std::cos(phi) * t + s * std::sin(phi) * b + (1.0 - omc) * l;
                const double weight = cosineWeighted ? glm::dot(d, up) : 1.0;
                total += weight;
                if (!analytic::sphereHit({p, d}, centre, radius)) lit += weight;
            }
        return lit / total;
    }
    glm::dvec3 groundPoint(uint32_t x, uint32_t y) const {
        const analytic::Ray r = analytic::pixelRay(scene, x, y, kWidth, kHeight);
        return r.origin + *analytic::groundHit(r, 0.0) * r.direction;
    }
};

TEST(PathTracerTest, PenumbraWidthOfASphereShadowMatchesGeometry) {
    const SphereShadowScene setup;
    const uint32_t w = SphereShadowScene::kWidth, h = SphereShadowScene::kHeight;
    const auto tracer = makeTracer(setup.scene);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(w, h, 256);
    o.maxDepth = 1;
    o.jitter = false; // every sample through the pixel centre, where the expectation is computed
    const PathTracedImage image = tracer->render(o);

    const glm::dvec3 l = glm::normalize(glm::dvec3(setup.scene.sun.toSun)), up(0.0, 1.0, 0.0);
    std::vector<double> measured(w, 0.0), expected(w, 0.0);
    const double unshadowed = double(setup.albedo.r) * glm::dot(l, up); // a * E / pi * pi, sun.color 1
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            measured[x] += image.mean.at(x, y).r / unshadowed / h;
            expected[x] += setup.expectedVisibility(setup.groundPoint(x, y), true) / h;
        }
    // Lit on the left (x < edge), shadowed on the right: first crossings of 0.9 and 0.1.
    auto crossing = [&](const std::vector<double>& v, double level) {
        for (uint32_t x = 1; x < w; ++x)
            if (v[x] < level) return double(x - 1) + (v[x - 1] - level) / (v[x - 1] - v[x]);
        return -1.0;
    };
    const double metresPerPixel = 2.0 * SphereShadowScene::kHalfWidth / w;
    const double expectedWidth = (crossing(expected, 0.1) - crossing(expected, 0.9)) * metresPerPixel;
    const double measuredWidth = (crossing(measured, 0.1) - crossing(measured, 0.9)) * metresPerPixel;
    std::printf("10%%-90%% penumbra width: geometry %.4f m, path traced %.4f m\n", expectedWidth, measuredWidth);
    ASSERT_GT(expectedWidth, 10.0 * metresPerPixel); // resolved by the image
    EXPECT_GT(expected.front(), 0.99);
    EXPECT_LT(expected.back(), 0.01);
    EXPECT_NEAR(measuredWidth, expectedWidth, 0.08 * expectedWidth);
    EXPECT_NEAR(crossing(measured, 0.5), crossing(expected, 0.5), 1.0); // pixels
}

// sunVisibility (the shadow experiment's soft-shadow truth) is the share of the disc each pixel
// sees: against the geometric share within 4 standard errors of its Monte Carlo estimate, the
// same for 1 and 2 threads, and exactly 0 or 1 for a point sun.
TEST(PathTracerTest, SunVisibilityIsTheShareOfTheDiscThePixelSees) {
    SphereShadowScene setup;
    const uint32_t w = SphereShadowScene::kWidth, h = SphereShadowScene::kHeight, samples = 256;
    const auto tracer = makeTracer(setup.scene);
    ASSERT_TRUE(tracer);
    const ImageF v = tracer->sunVisibility(options(w, h, 1), samples);
    int penumbra = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const double expected = setup.expectedVisibility(setup.groundPoint(x, y), false);
            const double tolerance = 4.0 * std::sqrt(std::max(expected * (1.0 - expected), 1e-4) / samples) + 1e-3;
            EXPECT_NEAR(v.at(x, y).r, expected, tolerance) << x << "," << y;
            EXPECT_EQ(v.at(x, y).a, 1.0f);
            penumbra += expected > 0.05 && expected < 0.95;
        }
    EXPECT_GT(penumbra, 100) << "the image must cross the penumbra";
    PathTracerOptions one = options(w, h, 1);
    one.threads = 1;
    EXPECT_EQ(tracer->sunVisibility(one, samples).rgba, v.rgba);

    setup.scene.sun.angularDiameterDeg = 0.0f;
    const auto point = makeTracer(setup.scene);
    ASSERT_TRUE(point);
    const ImageF hard = point->sunVisibility(options(w, h, 1), samples);
    for (size_t i = 0; i < hard.rgba.size(); i += 4) EXPECT_TRUE(hard.rgba[i] == 0.0f || hard.rgba[i] == 1.0f);
}

// Direct light of a point light on a diffuse plane: the path tracer, today's ReferenceRenderer
// and the formula albedo * color * intensity * attenuation * N.L agree.
TEST(PathTracerTest, PointLightOnDiffusePlaneMatchesReferenceRendererAndFormula) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    scene.ambient = glm::vec3(0.0f);
    const glm::vec3 albedo(0.7f, 0.5f, 0.3f);
    scene.planes.push_back({0.0f, diffuse(albedo), true});
    PointLight light;
    light.position = {0.3f, 1.5f, -2.0f};
    light.color = {1.0f, 0.9f, 0.8f};
    light.intensity = 4.0f;
    light.range = 8.0f;
    scene.pointLights.push_back(light);
    analytic::setCamera(scene, {0.0f, 2.0f, 3.0f}, {0.0f, 0.0f, -2.0f}, 50.0f, 1.0f);
    const uint32_t w = 40, h = 40;
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(w, h, 4);
    o.jitter = false;
    const PathTracedImage traced = tracer->render(o);
    ReferenceOptions ro;
    ro.threads = kThreads;
    const ImageF old = render(scene, w, h, ro);
    int compared = 0;
    double worstOld = 0.0, worstFormula = 0.0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const analytic::Ray r = analytic::pixelRay(scene, x, y, w, h);
            const std::optional<double> tg = analytic::groundHit(r, 0.0);
            if (!tg) continue;
            const glm::dvec3 p = r.origin + *tg * r.direction, toLight = glm::dvec3(light.position) - p;
            const double d = glm::length(toLight), ndl = toLight.y / d;
            const glm::dvec3 formula = glm::dvec3(albedo) * glm::dvec3(light.color) * double(light.intensity) *
                                       double(pointAttenuation(float(d), light.range)) * ndl;
            const glm::vec4 m = traced.mean.at(x, y), ref = old.at(x, y);
            if (ref.a != 1.0f || formula.g < 1e-3) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) {
                worstOld = std::max(worstOld, std::abs(m[c] - ref[c]) / std::max(double(ref[c]), 1e-6));
                worstFormula = std::max(worstFormula, std::abs(m[c] - formula[c]) / formula[c]);
            }
        }
    std::printf("compared %d pixels: worst relative error %.3g against ReferenceRenderer, %.3g against the formula\n",
                compared, worstOld, worstFormula);
    EXPECT_GT(compared, 600);
    EXPECT_LE(worstOld, 1e-4);
    EXPECT_LE(worstFormula, 1e-4);
}

// As above for a spot light: times smoothstep(cosOuter, cosInner, cos off the axis).
TEST(PathTracerTest, SpotLightOnDiffusePlaneMatchesFormula) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    scene.ambient = glm::vec3(0.0f);
    const glm::vec3 albedo(0.6f);
    scene.planes.push_back({0.0f, diffuse(albedo), true});
    SpotLight spot;
    spot.position = {0.0f, 2.0f, -1.0f};
    spot.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
    spot.intensity = 5.0f;
    spot.range = 9.0f;
    spot.cosInner = 0.95f;
    spot.cosOuter = 0.8f;
    scene.spotLights.push_back(spot);
    analytic::setCamera(scene, {0.0f, 3.0f, 3.0f}, {0.0f, 0.0f, -1.0f}, 50.0f, 1.0f);
    const uint32_t w = 40, h = 40;
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(w, h, 1);
    o.jitter = false;
    const PathTracedImage traced = tracer->render(o);
    int inside = 0, edge = 0;
    double worst = 0.0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const analytic::Ray r = analytic::pixelRay(scene, x, y, w, h);
            const glm::dvec3 p = r.origin + *analytic::groundHit(r, 0.0) * r.direction;
            const glm::dvec3 toLight = glm::dvec3(spot.position) - p;
            const double d = glm::length(toLight), ndl = toLight.y / d;
            const double c = glm::dot(glm::dvec3(spot.direction), -toLight / d);
            const double k = std::clamp((c - spot.cosOuter) / (spot.cosInner - spot.cosOuter), 0.0, 1.0);
            const double expected = albedo.r * spot.intensity * pointAttenuation(float(d), spot.range) * ndl *
                                    k * k * (3.0 - 2.0 * k);
            const double actual = traced.mean.at(x, y).r;
            if (expected == 0.0) {
                EXPECT_EQ(actual, 0.0);
                continue;
            }
            (k < 1.0 ? edge : inside)++;
            worst = std::max(worst, std::abs(actual - expected) / expected);
        }
    std::printf("%d pixels inside the inner cone, %d between the cones, worst relative error %.3g\n", inside, edge,
                worst);
    EXPECT_GT(inside, 20);
    EXPECT_GT(edge, 20);
    EXPECT_LE(worst, 5e-4); // float hit points on the steep edge of the cone: 1.5e-4 seen
}

// An emissive sphere of radiance Le lights a diffuse plane with irradiance pi Le sin^2(alpha)
// cos(theta) (alpha its angular radius, theta its centre's angle off the normal, while the whole
// sphere is above the horizon), found only by BRDF sampling: the per-pixel z-scores have mean
// about 0 and mean square about 1.
TEST(PathTracerTest, EmissiveSphereLightsPlaneAsItsSolidAngleSays) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    scene.ambient = glm::vec3(0.0f);
    const glm::vec3 albedo(0.5f);
    scene.planes.push_back({0.0f, diffuse(albedo), true});
    ReferenceMaterial lamp = diffuse(glm::vec3(1.0f));
    lamp.emissive = 2.0f;
    const glm::dvec3 centre(0.0, 2.0, 0.0);
    scene.spheres.push_back({glm::vec3(centre), 1.0f, lamp, true});
    analytic::setCamera(scene, {0.0f, 0.6f, 5.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 1.0f);
    const uint32_t w = 32, h = 32;
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(w, h, 64);
    o.jitter = false;
    o.maxDepth = 1; // light straight from the lamp, not from the lamp's reflection of the plane
    const PathTracedImage traced = tracer->render(o);
    double sumZ = 0.0, sumZ2 = 0.0;
    int compared = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const analytic::Ray r = analytic::pixelRay(scene, x, y, w, h);
            const std::optional<double> tg = analytic::groundHit(r, 0.0);
            if (!tg || analytic::sphereHit(r, centre, 1.0)) continue;
            const glm::dvec3 p = r.origin + *tg * r.direction, toCentre = centre - p;
            const double dist = glm::length(toCentre), sinAlpha = 1.0 / dist, cosTheta = toCentre.y / dist;
            if (std::acos(cosTheta) + std::asin(sinAlpha) >= M_PI / 2.0) continue;
            const double expected = albedo.r * lamp.emissive * sinAlpha * sinAlpha * cosTheta;
            const double se = traced.standardError.at(x, y).r;
            if (!(se > 0.0)) continue;
            const double z = (traced.mean.at(x, y).r - expected) / se;
            sumZ += z;
            sumZ2 += z * z;
            ++compared;
        }
    const double meanZ = sumZ / compared, meanZ2 = sumZ2 / compared;
    std::printf("%d pixels: mean z %.3f, mean z^2 %.3f\n", compared, meanZ, meanZ2);
    EXPECT_GT(compared, 200);
    EXPECT_LT(std::abs(meanZ), 4.0 / std::sqrt(double(compared)));
    EXPECT_GT(meanZ2, 0.7);
    EXPECT_LT(meanZ2, 1.4);
}

// Everything at once: meshes, spheres, a plane, a disc sun, point and spot lights, a sky gradient,
// glossy and metallic materials.
ReferenceScene mixedScene() {
    ReferenceScene scene;
    scene.sun.toSun = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    scene.sun.color = {1.0f, 0.95f, 0.88f};
    scene.sun.intensity = 1.6f;
    scene.sun.angularDiameterDeg = 2.0f;
    scene.planes.push_back({0.0f, diffuse({0.5f, 0.45f, 0.4f}), true});
    ReferenceMaterial glossy;
    glossy.albedo = {0.8f, 0.3f, 0.2f};
    glossy.specular = 0.2f;
    glossy.shininess = 16.0f;
    scene.spheres.push_back({{0.0f, 1.0f, 0.0f}, 1.0f, glossy, true});
    ReferenceMaterial metal;
    metal.model = MaterialModel::MetallicRoughness;
    metal.albedo = {0.9f, 0.7f, 0.4f};
    metal.metallic = 1.0f;
    metal.roughness = 0.6f;
    const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.8f, 0.5f, -0.5f)), 0.6f,
                                        glm::vec3(0.0f, 1.0f, 0.0f));
    scene.meshes.push_back({makeCube(1.0f), world, metal, true});
    PointLight point;
    point.position = {-1.5f, 1.0f, 1.0f};
    point.color = {0.4f, 0.6f, 1.0f};
    point.intensity = 2.0f;
    scene.pointLights.push_back(point);
    SpotLight spot;
    spot.position = {0.0f, 3.0f, 2.0f};
    spot.direction = glm::normalize(glm::vec3(0.0f, -1.0f, -0.5f));
    spot.intensity = 3.0f;
    scene.spotLights.push_back(spot);
    analytic::setCamera(scene, {0.5f, 2.0f, 5.0f}, {0.3f, 0.6f, 0.0f}, 50.0f, 1.5f);
    return scene;
}

glm::vec3 skyGradient(glm::vec3 d) {
    return glm::mix(glm::vec3(0.3f, 0.35f, 0.4f), glm::vec3(0.15f, 0.3f, 0.7f), std::max(d.y, 0.0f));
}

TEST(PathTracerTest, SameImageForAnyThreadCount) {
    const auto tracer = makeTracer(mixedScene());
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(48, 32, 4);
    o.sky = skyGradient;
    o.tileSize = 8;
    o.threads = 1;
    const PathTracedImage one = tracer->render(o);
    o.threads = 2;
    const PathTracedImage two = tracer->render(o);
    EXPECT_EQ(one.mean.rgba, two.mean.rgba);
    EXPECT_EQ(one.standardError.rgba, two.standardError.rgba);
    EXPECT_EQ(one.rays, two.rays);
    EXPECT_EQ(one.invalidSamples, 0u);
    o.seed += 1;
    EXPECT_NE(tracer->render(o).mean.rgba, one.mean.rgba); // the seed matters
}

// RMS error against an independent high-sample image, less that image's own noise, falls as
// N^-1/2: the least-squares slope of log error over log N lies in [-0.6, -0.4].
TEST(PathTracerTest, ErrorFallsAsOneOverSquareRootOfSamples) {
    const auto tracer = makeTracer(mixedScene());
    ASSERT_TRUE(tracer);
    PathTracerOptions o = options(24, 16, 1024);
    o.sky = skyGradient;
    o.seed = 1;
    const PathTracedImage reference = tracer->render(o);
    double referenceNoise = 0.0; // mean squared standard error of the reference
    for (size_t i = 0; i < reference.standardError.rgba.size(); ++i)
        if (i % 4 != 3) referenceNoise += double(reference.standardError.rgba[i]) * reference.standardError.rgba[i];
    referenceNoise /= double(reference.standardError.rgba.size()) * 0.75;

    std::vector<double> logN, logError;
    for (uint32_t spp : {4u, 8u, 16u, 32u, 64u}) {
        o.samplesPerPixel = spp;
        o.seed = 2;
        const PathTracedImage image = tracer->render(o);
        double sumSq = 0.0;
        size_t count = 0;
        for (size_t i = 0; i < image.mean.rgba.size(); ++i)
            if (i % 4 != 3) {
                const double d = double(image.mean.rgba[i]) - reference.mean.rgba[i];
                sumSq += d * d;
                ++count;
            }
        const double mse = sumSq / double(count) - referenceNoise;
        ASSERT_GT(mse, 0.0);
        std::printf("spp %3u: RMS error %.5f\n", spp, std::sqrt(mse));
        logN.push_back(std::log(double(spp)));
        logError.push_back(0.5 * std::log(mse));
    }
    const double n = double(logN.size());
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < logN.size(); ++i) {
        mx += logN[i] / n;
        my += logError[i] / n;
    }
    double sxy = 0.0, sxx = 0.0;
    for (size_t i = 0; i < logN.size(); ++i) {
        sxy += (logN[i] - mx) * (logError[i] - my);
        sxx += (logN[i] - mx) * (logN[i] - mx);
    }
    const double slope = sxy / sxx;
    std::printf("slope of log RMS error over log spp: %.3f (reference RMS noise %.5f)\n", slope,
                std::sqrt(referenceNoise));
    EXPECT_GE(slope, -0.6);
    EXPECT_LE(slope, -0.4);
}

// Embree's hits against the hand-written Bvh on the same world-space triangles.
TEST(PathTracerTest, EmbreeHitDistancesMatchTheBvh) {
    ReferenceScene scene;
    const glm::mat4 sphereWorld = glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.2f, 0.1f));
    const glm::mat4 cubeWorld = glm::rotate(glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.8f, -0.3f, 0.4f)),
                                                       glm::vec3(1.2f, 0.7f, 1.0f)),
                                            0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    scene.meshes.push_back({makeUvSphere(1.0f, 48, 24), sphereWorld, {}, true});
    scene.meshes.push_back({makeCube(1.3f), cubeWorld, {}, true});
    std::vector<BvhTriangle> triangles;
    for (const ReferenceMesh& m : scene.meshes)
        for (size_t i = 0; i + 2 < m.mesh.indices.size(); i += 3) {
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = glm::vec3(glm::dmat4(m.world) * glm::dvec4(m.mesh.vertices[m.mesh.indices[i + k]].position, 1.0));
            triangles.push_back({p[0], p[1], p[2]});
        }
    const Bvh bvh(triangles);
    Result<std::unique_ptr<EmbreeScene>> embree = EmbreeScene::create(scene, kThreads);
    ASSERT_TRUE(embree) << embree.error().message;

    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const int kRays = 20000;
    int hits = 0, mismatches = 0, occlusionMismatches = 0;
    for (int i = 0; i < kRays; ++i) {
        const glm::vec3 origin = 6.0f * glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 1e-3f);
        const glm::vec3 target = 2.0f * glm::vec3(unit(random), unit(random), unit(random));
        const ReferenceRay ray{origin, glm::normalize(target - origin)};
        const std::optional<BvhHit> a = bvh.closestHit(ray, 0.0f, 100.0f);
        const std::optional<SurfaceHit> b = (*embree)->intersect(ray, 0.0f, 100.0f);
        hits += a ? 1 : 0;
        if (a.has_value() != b.has_value() || (a && std::abs(a->t - b->t) > 1e-4f * std::max(1.0f, a->t)))
            ++mismatches;
        if (bvh.anyHit(ray, 0.0f, 6.0f) != (*embree)->occluded(ray, 0.0f, 6.0f)) ++occlusionMismatches;
    }
    std::printf("%d rays, %d hits, %d closest-hit and %d occlusion disagreements\n", kRays, hits, mismatches,
                occlusionMismatches);
    EXPECT_GT(hits, kRays / 4);
    EXPECT_LE(mismatches, kRays / 2000);
    EXPECT_LE(occlusionMismatches, kRays / 2000);
}

// Rays from outside aimed exactly at the vertices and edge midpoints of a closed convex mesh
// must hit it (no leaks through shared edges with RTC_SCENE_FLAG_ROBUST).
TEST(PathTracerTest, EmbreeDoesNotLeakThroughSharedEdgesAndVertices) {
    ReferenceScene scene;
    const glm::mat4 world = glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1.0f, 1.0f, 0.3f)));
    scene.meshes.push_back({makeUvSphere(1.0f, 32, 16), world, {}, true});
    Result<std::unique_ptr<EmbreeScene>> embree = EmbreeScene::create(scene, kThreads);
    ASSERT_TRUE(embree) << embree.error().message;
    const MeshData& mesh = scene.meshes[0].mesh;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    int shots = 0, leaks = 0;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = mesh.vertices[mesh.indices[i + k]].position;
            const glm::vec3 b = mesh.vertices[mesh.indices[i + (k + 1) % 3]].position;
            for (const glm::vec3 local : {a, 0.5f * (a + b)}) {
                const glm::vec3 target(world * glm::vec4(local, 1.0f));
                const glm::vec3 origin = 4.0f * glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 1e-3f);
                const glm::vec3 d = glm::normalize(target - origin);
                if (glm::dot(d, glm::normalize(target)) > -0.2f) continue; // grazing or from behind
                ++shots;
                if (!(*embree)->intersect({origin, d}, 0.0f, 100.0f)) ++leaks;
            }
        }
    std::printf("%d rays at vertices and edge midpoints, %d leaks\n", shots, leaks);
    EXPECT_GT(shots, 1000);
    EXPECT_EQ(leaks, 0);
}

TEST(PathTracerTest, EmbreeSceneReportsSurfaceData) {
    ReferenceScene scene;
    scene.meshes.push_back({makeCube(2.0f), glm::mat4(1.0f), diffuse(glm::vec3(0.2f)), true});
    Result<std::unique_ptr<EmbreeScene>> embree = EmbreeScene::create(scene, kThreads);
    ASSERT_TRUE(embree) << embree.error().message;
    const std::optional<SurfaceHit> hit = (*embree)->intersect({{0.2f, 0.3f, 5.0f}, {0.0f, 0.0f, -1.0f}}, 0.0f, 100.0f);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 4.0f, 1e-5f);
    EXPECT_NEAR(hit->position.z, 1.0f, 1e-5f);
    EXPECT_NEAR(hit->geometricNormal.z, 1.0f, 1e-5f); // the +Z face, counter-clockwise from outside
    EXPECT_NEAR(hit->shadingNormal.z, 1.0f, 1e-5f);
    EXPECT_TRUE(hit->hasUv);
    EXPECT_EQ(hit->kind, SurfaceKind::Mesh);
    EXPECT_EQ(hit->material->albedo, glm::vec3(0.2f));
    EXPECT_EQ((*embree)->triangleCount(), 12u);
}

} // namespace
} // namespace penumbra
