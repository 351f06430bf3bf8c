// SPDX-License-Identifier: MIT
// The Monte Carlo estimator of all scattering orders: against the deterministic single
// scattering, against energy conservation, and for determinism. Small sample counts; the
// tolerances are 4 standard errors (plus the quadrature's own error where it matters).
#include "reference/AtmosphereReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;

AtmosphereReference make(const AtmosphereParams& params, const AtmosphereOptions& options) {
    Result<AtmosphereReference> r = AtmosphereReference::create(params, options);
    EXPECT_TRUE(r) << (r ? std::string() : r.error().message);
    return r ? std::move(r.value()) : AtmosphereReference::create(AtmosphereParams{}).value();
}

AtmosphereParams scaled(AtmosphereParams p, double scale) {
    p.rayleighScattering *= scale;
    p.mieScattering *= scale;
    p.mieExtinction *= scale;
    p.ozoneAbsorption *= scale;
    return p;
}

// Worst |value - expected| / (4 standard errors + relativeSlack * expected) over the channels.
double worstOverTolerance(const SkyEstimate& e, glm::dvec3 expected, double relativeSlack) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(e.mean[c] - expected[c]) /
                                    (4.0 * e.standardError[c] + relativeSlack * std::abs(expected[c]) + 1e-300));
    return worst;
}

struct View {
    double altitude, viewElevation, viewAzimuth, sunElevation;
};

TEST(AtmosphereMonteCarloTest, FirstOrderPathsMatchTheDeterministicSingleScattering) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p, {.samples = 40000, .maxScatteringOrder = 1});
    const View views[] = {{0.0, 90.0, 0.0, 30.0},  {0.0, 10.0, 0.0, 30.0},   {0.0, 5.0, 180.0, 5.0},
                          {1000.0, -90.0, 0.0, 30.0}, {0.0, 3.0, 0.0, -3.0}, {20e3, -2.0, 90.0, 10.0}};
    uint64_t stream = 0;
    for (const View& v : views) {
        const glm::dvec3 pos = positionAtAltitude(p, v.altitude);
        const glm::dvec3 dir = directionFromElevationAzimuth(v.viewElevation, v.viewAzimuth);
        const glm::dvec3 sun = directionFromElevationAzimuth(v.sunElevation, 0.0);
        const SkyEstimate e = atmosphere.skyLuminanceEstimate(pos, dir, sun, stream++);
        const glm::dvec3 expected = atmosphere.singleScattering(pos, dir, sun);
        const double worst = worstOverTolerance(e, expected, 1e-6);
        std::printf("alt %5.0f view %5.1f/%5.1f sun %5.1f: MC %.4e +- %.1e (b), single %.4e, worst %.2f\n", v.altitude,
                    v.viewElevation, v.viewAzimuth, v.sunElevation, e.mean.b, e.standardError.b, expected.b, worst);
        EXPECT_LE(worst, 1.0);
        EXPECT_GT(e.standardError.b, 0.0);
    }
}

TEST(AtmosphereMonteCarloTest, AllOrdersAreAtLeastSingleScattering) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p, {.samples = 20000});
    const View views[] = {{0.0, 90.0, 0.0, 30.0}, {0.0, 5.0, 90.0, 10.0}, {1000.0, -60.0, 0.0, 30.0}};
    uint64_t stream = 100;
    for (const View& v : views) {
        const glm::dvec3 pos = positionAtAltitude(p, v.altitude);
        const glm::dvec3 dir = directionFromElevationAzimuth(v.viewElevation, v.viewAzimuth);
        const glm::dvec3 sun = directionFromElevationAzimuth(v.sunElevation, 0.0);
        const SkyEstimate all = atmosphere.skyLuminanceEstimate(pos, dir, sun, stream++);
        const glm::dvec3 single = atmosphere.singleScattering(pos, dir, sun);
        std::printf("all orders / single: %.3f %.3f %.3f (+- %.3f b)\n", all.mean.r / single.r, all.mean.g / single.g,
                    all.mean.b / single.b, all.standardError.b / single.b);
        for (int c = 0; c < 3; ++c) EXPECT_GE(all.mean[c] + 4.0 * all.standardError[c], single[c]) << c;
    }
}

TEST(AtmosphereMonteCarloTest, MultipleScatteringShrinksWithTheScatteringCoefficients) {
    // A black ground, so that every order above the first needs two scatterings in the medium:
    // its share of the sky should fall about in proportion to the coefficients.
    double share[2] = {};
    const double scales[2] = {1.0, 0.1};
    for (int i = 0; i < 2; ++i) {
        AtmosphereParams p = scaled(AtmosphereParams{}, scales[i]);
        p.groundAlbedo = glm::dvec3(0.0);
        const AtmosphereReference atmosphere = make(p, {.samples = 100000, .minScatteringOrder = 2});
        const glm::dvec3 pos = positionAtAltitude(p, 0.0), dir = {0.0, 1.0, 0.0};
        const glm::dvec3 sun = directionFromElevationAzimuth(30.0, 0.0);
        const SkyEstimate higher = atmosphere.skyLuminanceEstimate(pos, dir, sun, 7);
        const double single = atmosphere.singleScattering(pos, dir, sun).b;
        share[i] = higher.mean.b / single;
        std::printf("scale %.1f: orders >= 2 / single (b) %.4f +- %.4f\n", scales[i], share[i],
                    higher.standardError.b / single);
        EXPECT_GT(higher.mean.b, 4.0 * higher.standardError.b);
    }
    EXPECT_LT(share[1], 0.25 * share[0]);
    EXPECT_GT(share[1], 0.02 * share[0]);
}

// With no absorption and a white ground every photon entering the atmosphere leaves it again:
// the flux leaving through the top sphere, scattered (integrated from skyLuminance over the sphere
// and the outgoing hemisphere) plus the unscattered beam (integrated from transmittance), equals
// the flux entering, pi * topRadius^2 per unit sun irradiance.
TEST(AtmosphereMonteCarloTest, WhiteFurnaceConservesEnergy) {
    AtmosphereParams p;
    p.mieExtinction = p.mieScattering;
    p.ozoneAbsorption = glm::dvec3(0.0);
    p.groundAlbedo = glm::dvec3(1.0);
    const AtmosphereReference atmosphere = make(p, {.stepsPerSegment = 32, .samples = 1});
    const glm::dvec3 sun(0.0, 1.0, 0.0);

    // Unscattered beam: rings of impact parameter s; chords that meet the ground carry nothing.
    const int rings = 400;
    const double ds = (p.topRadius - p.bottomRadius) / rings;
    glm::dvec3 beam(0.0);
    for (int i = 0; i < rings; ++i) {
        const double s = p.bottomRadius + (i + 0.5) * ds;
        beam += 2.0 * kPiD * s * ds * atmosphere.transmittance({s, -2.0 * p.topRadius, 0.0}, sun);
    }
    beam /= kPiD * p.topRadius * p.topRadius;

    // Scattered: x uniform on the top sphere (stratified), w cosine-weighted about the outward
    // normal; the estimate of the leaving flux / (pi R^2) is 4 pi * L(x, -w) per sample.
    const int strata = 200, perStratum = 1000;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    glm::dvec3 sum(0.0), sumSq(0.0);
    uint64_t stream = 0;
    for (int a = 0; a < strata; ++a)
        for (int k = 0; k < perStratum; ++k) {
            const double z = 1.0 - 2.0 * (a + uniform(rng)) / strata, phi = 2.0 * kPiD * uniform(rng);
            const double rxy = std::sqrt(std::max(0.0, 1.0 - z * z));
            const glm::dvec3 n(rxy * std::cos(phi), z, rxy * std::sin(phi)); // y: towards the sun
            const glm::dvec3 t = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1)));
            const glm::dvec3 b = glm::cross(n, t);
            const double u = uniform(rng), psi = 2.0 * kPiD * uniform(rng);
            const glm::dvec3 w = std::sqrt(u) * (std::cos(psi) * t + std::sin(psi) * b) + std::sqrt(1.0 - u) * n;
            const glm::dvec3 l = 4.0 * kPiD * atmosphere.skyLuminance(p.topRadius * n, -w, sun, stream++);
            sum += l;
            sumSq += l * l;
        }
    const double n = double(strata) * perStratum;
    const glm::dvec3 scattered = sum / n;
    // Ignoring the stratification overestimates the error: conservative.
    const glm::dvec3 error = glm::sqrt((sumSq / n - scattered * scattered) / (n - 1.0));
    for (int c = 0; c < 3; ++c) {
        std::printf("channel %d: scattered %.4f +- %.4f, beam %.4f, total %.4f\n", c, scattered[c], error[c], beam[c],
                    scattered[c] + beam[c]);
        EXPECT_NEAR(scattered[c] + beam[c], 1.0, 4.0 * error[c] + 1e-4);
    }
}

TEST(AtmosphereMonteCarloTest, SameSeedSameBitsAnyThreadCount) {
    const AtmosphereParams p;
    const glm::dvec3 pos = positionAtAltitude(p, 500.0), dir = directionFromElevationAzimuth(20.0, 30.0);
    const glm::dvec3 sun = directionFromElevationAzimuth(15.0, 0.0);
    const AtmosphereReference a = make(p, {.samples = 64, .seed = 1, .threads = 1});
    const AtmosphereReference b = make(p, {.samples = 64, .seed = 1, .threads = 2});
    const AtmosphereReference c = make(p, {.samples = 64, .seed = 2});
    EXPECT_EQ(a.skyLuminance(pos, dir, sun, 3), b.skyLuminance(pos, dir, sun, 3));
    EXPECT_NE(a.skyLuminance(pos, dir, sun, 3), c.skyLuminance(pos, dir, sun, 3));
    EXPECT_NE(a.skyLuminance(pos, dir, sun, 3), a.skyLuminance(pos, dir, sun, 4));

    const SkyCamera camera{.position = pos, .width = 4, .height = 3};
    const SkyImage one = a.renderSky(camera, sun, SkyEstimator::AllOrders);
    const SkyImage two = b.renderSky(camera, sun, SkyEstimator::AllOrders);
    EXPECT_EQ(one.pixels, two.pixels);
    EXPECT_EQ(one.standardError, two.standardError);
    ASSERT_EQ(one.pixels.size(), 12u);
}

TEST(AtmosphereSkyImageTest, PixelsLookWhereTheCameraSays) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p, {.stepsPerSegment = 16, .threads = 2});
    const glm::dvec3 sun = directionFromElevationAzimuth(20.0, 0.0);
    const glm::dvec3 pos = positionAtAltitude(p, 100.0);
    const auto expectPixel = [&](const SkyImage& image, uint32_t x, uint32_t y, glm::dvec3 dir) {
        const glm::vec3 expected(atmosphere.singleScattering(pos, dir, sun));
        const glm::vec3 got = image.pixels[size_t(y) * image.width + x];
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-6f * expected[c]) << x << "," << y;
    };
    // Pinhole 5x3 looking at azimuth 90 on the horizon: the centre pixel is forward; the middle
    // of the top row is tilted up by atan(2/3 tan(fov/2)).
    const SkyCamera pinhole{.position = pos, .forward = directionFromElevationAzimuth(0.0, 90.0), .verticalFovDeg = 60.0,
                            .width = 5, .height = 3};
    const SkyImage image = atmosphere.renderSky(pinhole, sun, SkyEstimator::SingleScattering);
    EXPECT_TRUE(image.standardError.empty());
    expectPixel(image, 2, 1, pinhole.forward);
    expectPixel(image, 2, 0, directionFromElevationAzimuth(glm::degrees(std::atan(2.0 / 3.0 * std::tan(kPiD / 6.0))), 90.0));
    // Lat-long 8x4 with forward -z: column x is azimuth (2 (x + 0.5) / 8 - 1) 180, row y
    // elevation (0.5 - (y + 0.5) / 4) 180.
    const SkyCamera latLong{.position = pos, .width = 8, .height = 4};
    const SkyImage sky = atmosphere.renderSkyLatLong(latLong, sun, SkyEstimator::SingleScattering);
    expectPixel(sky, 4, 1, directionFromElevationAzimuth(22.5, 22.5));
    expectPixel(sky, 1, 0, directionFromElevationAzimuth(67.5, -112.5));
    expectPixel(sky, 6, 3, directionFromElevationAzimuth(-67.5, 112.5));
}

} // namespace
} // namespace penumbra
