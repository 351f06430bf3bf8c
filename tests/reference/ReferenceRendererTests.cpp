// SPDX-License-Identifier: MIT
#include "reference/ReferenceRenderer.h"

#include "penumbra/hierarchy/Primitives.h"
#include "reference/ImageMetrics.h"
#include "reference/ReferenceLighting.h"
#include "reference/AnalyticScenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace penumbra {
namespace {

using analytic::Ray;

constexpr uint32_t kTessSegments = 256, kTessRings = 128;

ReferenceScene sunlitScene() {
    ReferenceScene scene;
    scene.sun.toSun = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    scene.sun.color = {1.0f, 0.95f, 0.88f};
    scene.sun.intensity = 1.6f;
    scene.ambient = glm::vec3(0.55f, 0.65f, 0.85f) * 0.3f;
    return scene;
}

ReferenceMaterial material(glm::vec3 albedo, float specular, float shininess) {
    ReferenceMaterial m;
    m.albedo = albedo;
    m.specular = specular;
    m.shininess = shininess;
    return m;
}

glm::dvec3 sunRadiance(const ReferenceScene& s) { return glm::dvec3(s.sun.color) * double(s.sun.intensity); }

double relativeError(glm::vec4 actual, glm::dvec3 expected) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(actual[c] - expected[c]) / std::max(std::abs(expected[c]), 1e-6));
    return worst;
}

// Classification of every pixel, with a helper asking whether its 3x3 neighbourhood agrees.
struct Labels {
    uint32_t w, h;
    std::vector<int> label;
    bool uniform(uint32_t x, uint32_t y) const {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = int(x) + dx, ny = int(y) + dy;
                if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) return false;
                if (label[size_t(ny) * w + nx] != label[size_t(y) * w + x]) return false;
            }
        return true;
    }
};

// Shades the sphere at the analytic intersection for every pixel away from the silhouette and the
// terminator (where tessellation moves the shadow edge) and returns the worst relative error.
double sphereError(const ReferenceScene& scene, const ImageF& image, glm::dvec3 centre, double radius,
                   const ReferenceMaterial& m, int& compared) {
    const glm::dvec3 l = glm::normalize(glm::dvec3(scene.sun.toSun)), eye = analytic::cameraPosition(scene);
    double worst = 0.0;
    compared = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const Ray r = analytic::pixelRay(scene, x, y, image.width, image.height);
            const std::optional<double> t = analytic::sphereHit(r, centre, radius);
            if (!t) continue;
            const glm::dvec3 p = r.origin + *t * r.direction, n = glm::normalize(p - centre);
            const glm::dvec3 v = glm::normalize(eye - p);
            if (glm::dot(n, v) < 0.5 || std::abs(glm::dot(n, l)) < 0.2) continue;
            const glm::dvec3 expected =
                analytic::blinnPhong(n, l, v, m, sunRadiance(scene), scene.ambient, glm::dot(n, l) > 0 ? 1 : 0);
            worst = std::max(worst, relativeError(image.at(x, y), expected));
            EXPECT_EQ(image.at(x, y).a, 1.0f);
            ++compared;
        }
    return worst;
}

TEST(ReferenceRendererTest, TessellatedSphereMatchesBlinnPhong) {
    ReferenceScene scene = sunlitScene();
    const ReferenceMaterial m = material({0.8f, 0.5f, 0.3f}, 0.5f, 32.0f);
    scene.meshes.push_back({makeUvSphere(1.0f, kTessSegments, kTessRings), glm::mat4(1.0f), m, true});
    analytic::setCamera(scene, {0.0f, 0.8f, 3.5f}, {0.0f, 0.0f, 0.0f}, 45.0f, 1.0f);
    const ImageF image = render(scene, 128, 128);
    int compared = 0;
    const double worst = sphereError(scene, image, glm::dvec3(0.0), 1.0, m, compared);
    std::printf("compared %d sphere pixels, worst relative error %.3g\n", compared, worst);
    EXPECT_GT(compared, 3000);
    EXPECT_LE(worst, 1e-3);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f)); // a miss: black, alpha 0
}

TEST(ReferenceRendererTest, AnalyticSphereMatchesBlinnPhongTightly) {
    ReferenceScene scene = sunlitScene();
    const ReferenceMaterial m = material({0.3f, 0.6f, 0.9f}, 0.8f, 64.0f);
    scene.spheres.push_back({{0.5f, 0.2f, -0.3f}, 0.9f, m, true});
    analytic::setCamera(scene, {1.0f, 1.5f, 3.0f}, {0.5f, 0.2f, -0.3f}, 45.0f, 1.25f);
    const ImageF image = render(scene, 100, 80);
    int compared = 0;
    EXPECT_LE(sphereError(scene, image, glm::dvec3(0.5, 0.2, -0.3), 0.9, m, compared), 1e-5);
    EXPECT_GT(compared, 1000);
}

TEST(ReferenceRendererTest, SphereShadowOnPlaneMatchesAnalyticShadow) {
    ReferenceScene scene = sunlitScene();
    scene.sun.toSun = glm::normalize(glm::vec3(0.5f, 0.8f, 0.3f));
    const glm::dvec3 centre(0.0, 1.3, 0.0);
    const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(centre));
    scene.meshes.push_back({makeUvSphere(1.0f, kTessSegments, kTessRings), world, material({0.8f, 0.8f, 0.8f}, 0.5f, 32.0f), true});
    const ReferenceMaterial ground = material({0.5f, 0.45f, 0.4f}, 0.3f, 16.0f);
    scene.planes.push_back({0.0f, ground, true});
    // Opposite the sun, so the shadow lies between the camera and the sphere.
    analytic::setCamera(scene, {-4.5f, 5.5f, -3.0f}, {-0.4f, 0.3f, -0.2f}, 50.0f, 160.0f / 120.0f);
    const uint32_t w = 160, h = 120;
    const ReferenceRenderer renderer(scene);
    const ReferenceAovs aovs = renderer.renderAovs(w, h);
    const ImageF image = renderer.render(w, h);

    const glm::dvec3 l = glm::normalize(glm::dvec3(scene.sun.toSun)), eye = analytic::cameraPosition(scene);
    Labels labels{w, h, std::vector<int>(size_t(w) * h, -1)}; // -1 not ground, 0 shadowed, 1 lit
    std::vector<uint8_t> mask(labels.label.size(), 0), expectedLit(labels.label.size(), 0);
    std::vector<glm::dvec3> groundPoint(labels.label.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const Ray r = analytic::pixelRay(scene, x, y, w, h);
            const std::optional<double> tg = analytic::groundHit(r, 0.0);
            if (!tg || analytic::sphereHit(r, centre, 1.0)) continue;
            const size_t i = size_t(y) * w + x;
            groundPoint[i] = r.origin + *tg * r.direction;
            const bool shadowed = analytic::sphereHit({groundPoint[i], l}, centre, 1.0).has_value();
            labels.label[i] = shadowed ? 0 : 1;
            mask[i] = 1;
            expectedLit[i] = shadowed ? 0 : 1;
        }
    const size_t groundPixels = size_t(std::count(mask.begin(), mask.end(), 1));
    const size_t shadowedPixels = size_t(std::count(labels.label.begin(), labels.label.end(), 0));
    ASSERT_GT(groundPixels, 5000u);
    ASSERT_GT(shadowedPixels, 500u);
    const double misclassified = metrics::shadowMisclassification(expectedLit, aovs.lit, mask);
    std::printf("ground %zu, shadowed %zu, misclassified %.5f%%\n", groundPixels, shadowedPixels, misclassified * 100.0);

    EXPECT_LE(misclassified, 0.005);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!mask[i]) continue;
            ASSERT_EQ(aovs.hit[i], 1);
            EXPECT_NEAR(aovs.position[i].y, 0.0f, 1e-5f);
            if (aovs.lit[i] != expectedLit[i]) {
                EXPECT_FALSE(labels.uniform(x, y)) << "misclassified away from the shadow edge at " << x << "," << y;
                continue;
            }
            const glm::dvec3 p = groundPoint[i];
            const glm::dvec3 expected = analytic::blinnPhong({0, 1, 0}, l, glm::normalize(eye - p), ground,
                                                             sunRadiance(scene), scene.ambient, expectedLit[i]);
            EXPECT_LE(relativeError(image.at(x, y), expected), 1e-4) << x << "," << y;
        }
}

TEST(ReferenceRendererTest, BoxOnPlaneMatchesClosedForm) {
    ReferenceScene scene = sunlitScene();
    scene.sun.toSun = glm::normalize(glm::vec3(-0.4f, 0.75f, 0.5f));
    const glm::mat4 boxWorld = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.5f, -0.2f)),
                                           glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const ReferenceMaterial boxMat = material({0.7f, 0.2f, 0.2f}, 0.4f, 24.0f), groundMat = material({0.6f, 0.6f, 0.55f}, 0.1f, 8.0f);
    scene.meshes.push_back({makeCube(1.0f), boxWorld, boxMat, true});
    scene.meshes.push_back({makePlane(20.0f, 20.0f, 4), glm::mat4(1.0f), groundMat, true});
    analytic::setCamera(scene, {3.5f, 2.5f, 0.8f}, {0.5f, 0.3f, -0.4f}, 32.0f, 128.0f / 96.0f);
    const uint32_t w = 128, h = 96;
    const ReferenceRenderer renderer(scene);
    const ReferenceAovs aovs = renderer.renderAovs(w, h);
    const ImageF image = renderer.render(w, h);

    const glm::dmat4 world(boxWorld), viewProj = glm::dmat4(scene.proj) * glm::dmat4(scene.view);
    const glm::dvec3 l = glm::normalize(glm::dvec3(scene.sun.toSun)), eye = analytic::cameraPosition(scene);
    const glm::dvec3 half(0.5);
    Labels labels{w, h, std::vector<int>(size_t(w) * h, -1)}; // -1 miss, 2 * surface + lit
    std::vector<uint8_t> expectedLit(labels.label.size(), 0), mask(labels.label.size(), 0);
    std::vector<glm::dvec3> points(labels.label.size()), normals(labels.label.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            const Ray r = analytic::pixelRay(scene, x, y, w, h);
            glm::dvec3 n(0.0, 1.0, 0.0);
            int face = 6; // ground
            std::optional<double> t = analytic::boxHit(r, world, half, &n, &face);
            if (!t) {
                t = analytic::groundHit(r, 0.0);
                const glm::dvec3 p = r.origin + t.value_or(0.0) * r.direction;
                if (!t || std::abs(p.x) > 10.0 || std::abs(p.z) > 10.0) continue;
                n = {0.0, 1.0, 0.0};
                face = 6;
            }
            points[i] = r.origin + *t * r.direction;
            normals[i] = n;
            const bool lit =
                glm::dot(n, l) > 0.0 && (face < 6 || !analytic::boxHit({points[i], l}, world, half, nullptr, nullptr));
            labels.label[i] = face * 2 + (lit ? 1 : 0);
            expectedLit[i] = lit ? 1 : 0;
            mask[i] = 1;
        }
    int compared = 0, boxPixels = 0, groundShadow = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (mask[i] && aovs.lit[i] != expectedLit[i]) {
                EXPECT_FALSE(labels.uniform(x, y)) << "misclassified away from an edge at " << x << "," << y;
            }
            if (!labels.uniform(x, y)) continue;
            if (labels.label[i] < 0) {
                EXPECT_EQ(aovs.hit[i], 0) << x << "," << y;
                continue;
            }
            ASSERT_EQ(aovs.hit[i], 1) << x << "," << y;
            ++compared;
            const bool onBox = labels.label[i] < 12;
            boxPixels += onBox;
            groundShadow += labels.label[i] == 12;
            const glm::dvec3 p = points[i], n = normals[i];
            const glm::dvec3 expected = analytic::blinnPhong(n, l, glm::normalize(eye - p), onBox ? boxMat : groundMat,
                                                             sunRadiance(scene), scene.ambient, expectedLit[i]);
            EXPECT_LE(relativeError(image.at(x, y), expected), 1e-4) << x << "," << y;
            EXPECT_LE(glm::distance(glm::dvec3(aovs.normal[i]), n), 1e-5) << x << "," << y;
            EXPECT_LE(glm::distance(glm::dvec3(aovs.position[i]), p), 1e-4) << x << "," << y;
            const glm::dvec4 clip = viewProj * glm::dvec4(p, 1.0);
            EXPECT_NEAR(aovs.depth[i], clip.z / clip.w, 1e-6) << x << "," << y;
        }
    std::printf("box scene: compared %d pixels, %d on the box, %d in its shadow\n", compared, boxPixels, groundShadow);
    EXPECT_GT(compared, 8000);
    EXPECT_GT(boxPixels, 1500);
    EXPECT_GT(groundShadow, 500);
    EXPECT_LE(metrics::shadowMisclassification(expectedLit, aovs.lit, mask), 0.005);
}

ReferenceScene busyScene() {
    ReferenceScene scene = sunlitScene();
    scene.meshes.push_back({makeUvSphere(0.8f, 48, 24), glm::translate(glm::mat4(1.0f), glm::vec3(-1.0f, 0.8f, 0.0f)),
                            material({0.8f, 0.3f, 0.3f}, 0.5f, 32.0f), true});
    scene.meshes.push_back({makeCube(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0.5f, 0.3f)),
                            material({0.2f, 0.7f, 0.3f}, 0.2f, 16.0f), true});
    scene.spheres.push_back({{0.2f, 1.8f, -1.0f}, 0.4f, material({0.9f, 0.9f, 0.2f}, 0.6f, 48.0f), true});
    scene.planes.push_back({0.0f, material({0.5f, 0.5f, 0.5f}, 0.1f, 8.0f), true});
    scene.pointLights.push_back({{0.0f, 2.5f, 1.5f}, {1.0f, 0.6f, 0.3f}, 4.0f, 6.0f});
    scene.spotLights.push_back({{2.0f, 3.0f, 2.0f}, glm::normalize(glm::vec3(-0.5f, -1.0f, -0.5f)), {0.3f, 0.5f, 1.0f},
                                6.0f, 8.0f, 0.95f, 0.85f});
    analytic::setCamera(scene, {0.5f, 3.0f, 5.5f}, {0.0f, 0.5f, 0.0f}, 50.0f, 1.5f);
    return scene;
}

TEST(ReferenceRendererTest, OutputIsIdenticalForAnyThreadCount) {
    const ReferenceRenderer renderer(busyScene());
    ReferenceOptions options;
    options.sky = [](glm::vec3 d) { return glm::vec3(0.2f, 0.3f, 0.5f) * (1.0f + d.y); };
    options.threads = 1;
    const ImageF single = renderer.render(96, 64, options);
    const ReferenceAovs singleAovs = renderer.renderAovs(96, 64, options);
    for (uint32_t threads : {2u, 3u, 8u}) {
        options.threads = threads;
        const ImageF image = renderer.render(96, 64, options);
        ASSERT_EQ(image.rgba.size(), single.rgba.size());
        EXPECT_EQ(std::memcmp(image.rgba.data(), single.rgba.data(), image.rgba.size() * sizeof(float)), 0) << threads;
        const ReferenceAovs aovs = renderer.renderAovs(96, 64, options);
        EXPECT_EQ(aovs.hit, singleAovs.hit);
        EXPECT_EQ(aovs.lit, singleAovs.lit);
        EXPECT_EQ(std::memcmp(aovs.depth.data(), singleAovs.depth.data(), aovs.depth.size() * sizeof(float)), 0);
        EXPECT_EQ(std::memcmp(aovs.normal.data(), singleAovs.normal.data(), aovs.normal.size() * sizeof(glm::vec3)), 0);
    }
    // The point and spot lights add light on top of the sun-only image.
    ReferenceScene sunOnly = busyScene();
    sunOnly.pointLights.clear();
    sunOnly.spotLights.clear();
    options.threads = 0;
    EXPECT_GT(metrics::rmse(render(sunOnly, 96, 64, options), single), 1e-3);
}

TEST(ReferenceRendererTest, BackFacesFlipTheNormalAndMissesUseTheSky) {
    ReferenceScene scene = sunlitScene();
    scene.sun.toSun = {0.0f, 0.0f, -1.0f};
    const ReferenceMaterial m = material({0.5f, 0.5f, 0.5f}, 0.5f, 16.0f);
    scene.meshes.push_back({makeQuad(2.0f, 2.0f), glm::mat4(1.0f), m, true}); // faces +Z
    analytic::setCamera(scene, {0.0f, 0.0f, -3.0f}, {0.0f, 0.0f, 0.0f}, 60.0f, 1.0f);
    ReferenceOptions options;
    options.sky = [](glm::vec3 d) { return d * 0.5f + 0.5f; };
    const ReferenceRenderer renderer(scene);
    const ImageF image = renderer.render(33, 33, options);
    const ReferenceAovs aovs = renderer.renderAovs(33, 33, options);
    const size_t centre = 16 * 33 + 16;
    ASSERT_EQ(aovs.hit[centre], 1);
    EXPECT_EQ(aovs.normal[centre], glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(aovs.lit[centre], 1);
    const glm::dvec3 p(aovs.position[centre]);
    const glm::dvec3 expected = analytic::blinnPhong({0, 0, -1}, {0, 0, -1}, glm::normalize(analytic::cameraPosition(scene) - p),
                                                     m, sunRadiance(scene), scene.ambient, 1.0);
    EXPECT_LE(relativeError(image.at(16, 16), expected), 1e-5);
    const glm::dvec3 corner = analytic::pixelRay(scene, 0, 0, 33, 33).direction;
    const glm::vec4 sky = image.at(0, 0);
    EXPECT_EQ(aovs.hit[0], 0);
    EXPECT_EQ(aovs.depth[0], 1.0f);
    EXPECT_EQ(sky.a, 0.0f);
    EXPECT_LE(relativeError(sky, corner * 0.5 + 0.5), 1e-5);
}

TEST(ReferenceRendererTest, PointLightOnPlaneMatchesAttenuationAndShadow) {
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    const ReferenceMaterial m = material({0.6f, 0.6f, 0.6f}, 0.2f, 8.0f);
    scene.planes.push_back({0.0f, m, true});
    const glm::dvec3 lightPos(0.0, 2.0, 0.0), blocker(0.8, 1.0, 0.0);
    scene.spheres.push_back({glm::vec3(blocker), 0.3f, material({0.0f, 0.0f, 0.0f}, 0.0f, 1.0f), true});
    scene.pointLights.push_back({glm::vec3(lightPos), {1.0f, 0.5f, 0.25f}, 3.0f, 6.0f});
    analytic::setCamera(scene, {0.0f, 5.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 60.0f, 1.0f);
    const uint32_t w = 64, h = 64;
    const ImageF image = render(scene, w, h);
    const glm::dvec3 eye = analytic::cameraPosition(scene), radiance(3.0, 1.5, 0.75);
    Labels labels{w, h, std::vector<int>(size_t(w) * h, -1)};
    std::vector<glm::dvec3> expected(labels.label.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const Ray r = analytic::pixelRay(scene, x, y, w, h);
            const std::optional<double> t = analytic::groundHit(r, 0.0);
            if (!t || analytic::sphereHit(r, blocker, 0.3)) continue;
            const glm::dvec3 p = r.origin + *t * r.direction, toLight = lightPos - p;
            const double d = glm::length(toLight);
            const glm::dvec3 l = toLight / d;
            const std::optional<double> tb = analytic::sphereHit({p, l}, blocker, 0.3);
            const bool shadowed = tb && *tb < d;
            const double window = std::clamp(1.0 - std::pow(d / 6.0, 4.0), 0.0, 1.0);
            const double atten = window * window / (d * d + 1.0);
            const double spec = 0.2 * std::pow(std::max(glm::dot(glm::dvec3(0, 1, 0), glm::normalize(l + glm::normalize(eye - p))), 0.0), 8.0);
            expected[size_t(y) * w + x] = shadowed ? glm::dvec3(0.0) : radiance * atten * (glm::dvec3(m.albedo) * l.y + spec);
            labels.label[size_t(y) * w + x] = shadowed ? 0 : 1;
        }
    int compared = 0, shadowed = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (labels.label[i] < 0 || !labels.uniform(x, y)) continue;
            const glm::vec4 c = image.at(x, y);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[i][k], 1e-4 * expected[i][k] + 1e-7) << x << "," << y;
            ++compared;
            shadowed += labels.label[i] == 0;
        }
    EXPECT_GT(compared, 2000);
    EXPECT_GT(shadowed, 10);
}

TEST(ReferenceLightingTest, FalloffConeAndEmissive) {
    EXPECT_FLOAT_EQ(pointAttenuation(0.0f, 5.0f), 1.0f);
    EXPECT_FLOAT_EQ(pointAttenuation(5.0f, 5.0f), 0.0f);
    EXPECT_FLOAT_EQ(pointAttenuation(7.0f, 5.0f), 0.0f);
    const float half = 1.0f - 0.5f * 0.5f * 0.5f * 0.5f;
    EXPECT_FLOAT_EQ(pointAttenuation(2.5f, 5.0f), half * half / (2.5f * 2.5f + 1.0f));
    EXPECT_FLOAT_EQ(pointAttenuation(1.0f, 0.0f), 0.0f);

    SpotLight spot;
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.cosInner = 0.9f;
    spot.cosOuter = 0.7f;
    EXPECT_FLOAT_EQ(spotCone(spot, {0.0f, 1.0f, 0.0f}), 1.0f); // on the axis
    const float s = std::sqrt(1.0f - 0.8f * 0.8f);
    EXPECT_NEAR(spotCone(spot, {s, 0.8f, 0.0f}), 0.5f, 1e-5f); // halfway between the cones
    EXPECT_FLOAT_EQ(spotCone(spot, {1.0f, 0.0f, 0.0f}), 0.0f);

    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    ReferenceMaterial glow = material({0.2f, 0.4f, 0.6f}, 0.5f, 16.0f);
    glow.emissive = 2.0f;
    scene.spheres.push_back({{0.0f, 0.0f, 0.0f}, 1.0f, glow, true});
    analytic::setCamera(scene, {0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 1.0f);
    const glm::vec4 c = render(scene, 9, 9).at(4, 4);
    EXPECT_FLOAT_EQ(c.r, 0.4f);
    EXPECT_FLOAT_EQ(c.g, 0.8f);
    EXPECT_FLOAT_EQ(c.b, 1.2f);
}

} // namespace
} // namespace penumbra
