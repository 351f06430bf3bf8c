// SPDX-License-Identifier: MIT
// The environment light: its sampling density against the table it is built from (normalised,
// the samples follow it), and the path tracer lit by it against a closed form, once with
// next-event estimation + MIS and once by BRDF sampling alone (the same sky as a callback).
#include "reference/EnvironmentMap.h"

#include "reference/AnalyticScenes.h"
#include "reference/AtmosphereEnvironment.h"
#include "reference/AtmosphereReference.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceCache.h"
#include "reference/Sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <unistd.h>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;

// A lumpy table: a smooth gradient, a bright spot and a black band.
EnvironmentMap lumpyMap(uint32_t w, uint32_t h) {
    std::vector<glm::vec3> texels(size_t(w) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec3 d = EnvironmentMap::texelDirection(x, y, w, h);
            glm::vec3 v(0.2f + 0.5f * d.y + 0.5f, 0.3f, 0.1f + float(x) / float(w));
            if (glm::dot(d, glm::normalize(glm::vec3(0.5f, 0.6f, -0.3f))) > 0.95f) v *= 40.0f;
            if (y == h / 2 + 1) v = glm::vec3(0.0f);
            texels[size_t(y) * w + x] = v;
        }
    return EnvironmentMap(w, h, std::move(texels));
}

TEST(EnvironmentMapTest, PdfIntegratesToOneOverTheSphere) {
    const EnvironmentMap map = lumpyMap(16, 8);
    // A grid 8 times finer than the table in theta and phi: its cells lie inside texels.
    constexpr uint32_t kW = 16 * 8, kH = 8 * 8;
    double integral = 0.0;
    for (uint32_t y = 0; y < kH; ++y) {
        const double c0 = std::cos(kPiD * y / kH), c1 = std::cos(kPiD * (y + 1) / kH);
        for (uint32_t x = 0; x < kW; ++x)
            integral += double(map.pdf(EnvironmentMap::texelDirection(x, y, kW, kH))) * 2.0 * kPiD / kW * (c0 - c1);
    }
    std::printf("integral of the pdf over the sphere: %.7f\n", integral);
    EXPECT_NEAR(integral, 1.0, 1e-5);
    double probabilities = 0.0;
    for (uint32_t y = 0; y < map.height(); ++y)
        for (uint32_t x = 0; x < map.width(); ++x) probabilities += map.texelProbability(x, y);
    EXPECT_NEAR(probabilities, 1.0, 1e-6);
    // The black band is still sampled (its neighbours are not black), and the spot far more.
    EXPECT_GT(map.texelProbability(3, 5), 0.0);
}

TEST(EnvironmentMapTest, SamplesFollowTheTableAndReportTheirPdf) {
    const EnvironmentMap map = lumpyMap(16, 8);
    constexpr uint32_t kSamples = 200000;
    std::vector<double> count(size_t(map.width()) * map.height(), 0.0);
    double worstPdf = 0.0;
    for (uint32_t i = 0; i < kSamples; ++i) {
        SampleStream rng(7, i, 0);
        const EnvironmentSample s = map.sample(rng.next2());
        ASSERT_NEAR(glm::length(s.direction), 1.0f, 1e-5f);
        worstPdf = std::max(worstPdf, std::abs(double(s.pdf) - double(map.pdf(s.direction))) / double(s.pdf));
        EXPECT_EQ(s.radiance, map.radiance(s.direction));
        uint32_t x = 0, y = 0;
        map.texelOf(s.direction, x, y);
        count[size_t(y) * map.width() + x] += 1.0;
    }
    // Pearson's chi-square over the texels (all expected counts are well above 5 here).
    double chi2 = 0.0, minExpected = 1e300;
    for (uint32_t y = 0; y < map.height(); ++y)
        for (uint32_t x = 0; x < map.width(); ++x) {
            const double expected = map.texelProbability(x, y) * kSamples;
            minExpected = std::min(minExpected, expected);
            const double d = count[size_t(y) * map.width() + x] - expected;
            chi2 += d * d / expected;
        }
    const double dof = double(count.size() - 1);
    std::printf("chi-square %.1f over %.0f degrees of freedom (min expected count %.1f), worst pdf mismatch %.2g\n",
                chi2, dof, minExpected, worstPdf);
    EXPECT_GT(minExpected, 5.0);
    EXPECT_LT(chi2, dof + 5.0 * std::sqrt(2.0 * dof)); // 5 sigma of the chi-square distribution
    EXPECT_LT(worstPdf, 1e-3); // only at texel edges can rounding move a sample to its neighbour
}

TEST(EnvironmentMapTest, RadianceInterpolatesTexelCentresAndWrapsInAzimuth) {
    const EnvironmentMap map = lumpyMap(16, 8);
    for (uint32_t y : {0u, 3u, 7u})
        for (uint32_t x : {0u, 5u, 15u}) {
            const glm::vec3 want = map.texels()[size_t(y) * 16 + x];
            const glm::vec3 got = map.radiance(EnvironmentMap::texelDirection(x, y, 16, 8));
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-4f * (1.0f + want[k]));
        }
    // Halfway between the last and the first column: the mean of both.
    const double theta = kPiD * 3.5 / 8;
    const glm::vec3 seam(float(std::sin(theta)), float(std::cos(theta)), 0.0f); // phi = 0
    const glm::vec3 want = 0.5f * (map.texels()[3 * 16 + 15] + map.texels()[3 * 16 + 0]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(map.radiance(seam)[k], want[k], 1e-4f);
}

// L(w) = a + b (w . up). A convex diffuse sphere sees no other surface, so a point with normal n
// has irradiance a pi + b (2 pi / 3) (n . up) and radiance albedo (a + 2/3 b (n . up)).
struct SkyLitSphere {
    static constexpr float kA = 1.0f, kB = 0.9f;
    static constexpr uint32_t kSize = 24;
    const glm::vec3 albedo{0.7f, 0.5f, 0.3f};
    ReferenceScene scene;

    SkyLitSphere() {
        scene.sun.intensity = 0.0f;
        ReferenceMaterial m;
        m.albedo = albedo;
        m.specular = 0.0f;
        scene.spheres.push_back({{0.0f, 0.0f, 0.0f}, 1.0f, m, true});
        analytic::setCamera(scene, {0.0f, 1.5f, 3.5f}, {0.0f, 0.0f, 0.0f}, 40.0f, 1.0f);
    }
    static glm::vec3 sky(glm::vec3 d) { return glm::vec3(kA + kB * d.y); }
    static EnvironmentMap table() {
        constexpr uint32_t kW = 128, kH = 256; // fine in theta: bilinear error ~1e-5 of b
        std::vector<glm::vec3> texels(size_t(kW) * kH);
        for (uint32_t y = 0; y < kH; ++y)
            for (uint32_t x = 0; x < kW; ++x) texels[size_t(y) * kW + x] = sky(EnvironmentMap::texelDirection(x, y, kW, kH));
        return EnvironmentMap(kW, kH, std::move(texels));
    }
    // Every pixel centre on the sphere against the closed form, within 4 standard errors.
    void check(const PathTracedImage& image) const {
        int compared = 0;
        double worst = 0.0, meanZ = 0.0, meanRelative = 0.0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const analytic::Ray r = analytic::pixelRay(scene, x, y, kSize, kSize);
                const std::optional<double> t = analytic::sphereHit(r, glm::dvec3(0.0), 1.0);
                if (!t || image.mean.at(x, y).a != 1.0f) continue;
                const glm::dvec3 n = glm::normalize(r.origin + *t * r.direction);
                const glm::dvec3 expected = glm::dvec3(albedo) * (kA + 2.0 / 3.0 * kB * n.y);
                for (int c = 0; c < 3; ++c) {
                    const double se = image.standardError.at(x, y)[c];
                    const double z = (image.mean.at(x, y)[c] - expected[c]) / (se + 1e-4 * expected[c]);
                    worst = std::max(worst, std::abs(z));
                    meanZ += z;
                    meanRelative += (image.mean.at(x, y)[c] - expected[c]) / expected[c];
                }
                ++compared;
            }
        std::printf("compared %d pixels: worst |z| %.2f, mean z %.3f, mean relative error %.2e\n", compared, worst,
                    meanZ / (3.0 * compared), meanRelative / (3.0 * compared));
        EXPECT_GE(compared, 150);
        EXPECT_LT(worst, 4.5);
        EXPECT_LT(std::abs(meanZ / (3.0 * compared)), 0.25); // no bias across the pixels
    }
};

PathTracerOptions sphereOptions() {
    PathTracerOptions o;
    o.width = o.height = SkyLitSphere::kSize;
    o.samplesPerPixel = 32;
    o.threads = 2;
    o.jitter = false; // every sample through the pixel centre, where the closed form is evaluated
    return o;
}

TEST(EnvironmentMapTest, DiffuseSphereUnderLinearSkyMatchesClosedFormWithLightSampling) {
    const SkyLitSphere s;
    auto tracer = PathTracer::create(s.scene, 2);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = sphereOptions();
    o.environment = std::make_shared<const EnvironmentMap>(SkyLitSphere::table());
    const PathTracedImage image = (*tracer)->render(o);
    s.check(image);
    // Escaped camera rays see the sky itself.
    const analytic::Ray corner = analytic::pixelRay(s.scene, 0, 0, SkyLitSphere::kSize, SkyLitSphere::kSize);
    EXPECT_NEAR(image.mean.at(0, 0).r, SkyLitSphere::sky(glm::vec3(corner.direction)).r, 1e-3f);
    EXPECT_EQ(image.mean.at(0, 0).a, 0.0f);
}

TEST(EnvironmentMapTest, DiffuseSphereUnderLinearSkyMatchesClosedFormWithBrdfSamplingAlone) {
    const SkyLitSphere s;
    auto tracer = PathTracer::create(s.scene, 2);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = sphereOptions();
    o.sky = SkyLitSphere::sky;
    s.check((*tracer)->render(o));
}

TEST(EnvironmentMapTest, LightSamplingLowersTheNoiseOfAPeakedSky) {
    // A sky that is bright in a small cap: BRDF sampling rarely finds it, the light sampler does.
    const SkyLitSphere s;
    auto tracer = PathTracer::create(s.scene, 2);
    ASSERT_TRUE(tracer);
    const glm::vec3 toCap = glm::normalize(glm::vec3(0.3f, 1.0f, 0.4f));
    const auto sky = [toCap](glm::vec3 d) { return glm::vec3(glm::dot(d, toCap) > 0.98f ? 50.0f : 0.1f); };
    constexpr uint32_t kW = 256, kH = 128;
    std::vector<glm::vec3> texels(size_t(kW) * kH);
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) texels[size_t(y) * kW + x] = sky(EnvironmentMap::texelDirection(x, y, kW, kH));
    PathTracerOptions o = sphereOptions();
    o.environment = std::make_shared<const EnvironmentMap>(kW, kH, std::move(texels));
    const PathTracedImage withLight = (*tracer)->render(o);
    o.environment.reset();
    o.sky = sky;
    const PathTracedImage brdfOnly = (*tracer)->render(o);
    double a = 0.0, b = 0.0;
    for (size_t i = 0; i < withLight.standardError.rgba.size(); i += 4)
        if (withLight.mean.rgba[i + 3] == 1.0f) {
            a += withLight.standardError.rgba[i + 3];
            b += brdfOnly.standardError.rgba[i + 3];
        }
    std::printf("mean standard error: light sampling + MIS %.4f, BRDF sampling alone %.4f\n", a, b);
    EXPECT_LT(a, 0.5 * b);
}

TEST(EnvironmentMapTest, SameImageForAnyThreadCount) {
    const SkyLitSphere s;
    ReferenceScene scene = s.scene;
    scene.planes.push_back({-1.0f, s.scene.spheres[0].material, true});
    scene.sun.intensity = 1.0f;
    scene.sun.toSun = glm::normalize(glm::vec3(0.4f, 0.8f, 0.2f));
    auto tracer = PathTracer::create(scene, 2);
    ASSERT_TRUE(tracer);
    PathTracerOptions o = sphereOptions();
    o.jitter = true;
    o.samplesPerPixel = 4;
    o.tileSize = 8;
    o.environment = std::make_shared<const EnvironmentMap>(lumpyMap(32, 16));
    o.threads = 1;
    const PathTracedImage one = (*tracer)->render(o);
    o.threads = 2;
    const PathTracedImage two = (*tracer)->render(o);
    EXPECT_EQ(one.mean.rgba, two.mean.rgba);
    EXPECT_EQ(one.standardError.rgba, two.standardError.rgba);
    EXPECT_EQ(one.rays, two.rays);
    EXPECT_EQ(one.invalidSamples, 0u);
}

TEST(AtmosphereEnvironmentTest, TableIsSingleScatteringPlusHigherOrdersAndIsCached) {
    const AtmosphereParams params;
    AtmosphereTableOptions o;
    o.width = 8;
    o.height = 4;
    o.multipleWidth = 4;
    o.multipleHeight = 2;
    o.samples = 16;
    o.threads = 2;
    const glm::dvec3 toSun = directionFromElevationAzimuth(30.0, 40.0);
    auto table = atmosphereTable(params, 10.0, toSun, o);
    ASSERT_TRUE(table);
    ASSERT_EQ(table->size(), 32u);
    AtmosphereOptions single;
    single.stepsPerSegment = o.stepsPerSegment;
    const auto reference = AtmosphereReference::create(params, single);
    ASSERT_TRUE(reference);
    const glm::dvec3 camera = positionAtAltitude(params, 10.0);
    for (uint32_t y = 0; y < o.height; ++y)
        for (uint32_t x = 0; x < o.width; ++x) {
            const glm::dvec3 d(EnvironmentMap::texelDirection(x, y, o.width, o.height));
            const glm::dvec3 once = reference->singleScattering(camera, d, toSun);
            const glm::vec3 got = (*table)[size_t(y) * o.width + x];
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(got[k], float(once[k]) * 0.9999f) << x << "," << y; // higher orders add light
                EXPECT_LT(got[k], float(once[k]) * 3.0f + 1e-6f) << x << "," << y;
            }
        }

    std::string dir = (std::filesystem::temp_directory_path() / "penumbra-skytable-XXXXXX").string();
    ASSERT_NE(mkdtemp(dir.data()), nullptr);
    const ReferenceCache cache(dir);
    bool fromCache = true;
    auto first = cachedAtmosphereTable(&cache, params, 10.0, toSun, o, &fromCache);
    ASSERT_TRUE(first);
    EXPECT_FALSE(fromCache);
    EXPECT_EQ(*first, *table);
    auto second = cachedAtmosphereTable(&cache, params, 10.0, toSun, o, &fromCache);
    ASSERT_TRUE(second);
    EXPECT_TRUE(fromCache);
    EXPECT_EQ(*second, *table);
    EXPECT_NE(atmosphereTableKey(params, 10.0, toSun, o), atmosphereTableKey(params, 20.0, toSun, o));
    EXPECT_NE(atmosphereTableKey(params, 10.0, toSun, o), atmosphereTableKey(params, 10.0, glm::dvec3(0, 1, 0), o));
    AtmosphereParams hazy = params;
    hazy.mieScattering *= 2.0;
    EXPECT_NE(atmosphereTableKey(params, 10.0, toSun, o), atmosphereTableKey(hazy, 10.0, toSun, o));
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace penumbra
