// SPDX-License-Identifier: MIT
// The atmosphere reference against closed forms, independent brute-force quadratures and
// conservation laws; the Monte Carlo estimator against the deterministic one where both apply.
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

AtmosphereReference make(const AtmosphereParams& params, const AtmosphereOptions& options = {}) {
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

// Integral of exp(-h / H) over [h0, h1].
double exponentialColumn(double h0, double h1, double scaleHeight) {
    return scaleHeight * (std::exp(-h0 / scaleHeight) - std::exp(-h1 / scaleHeight));
}

// Integral of the ozone tent over [h0, h1], from the antiderivative of each linear piece.
double tentColumn(const AtmosphereParams& p, double h0, double h1) {
    const auto cumulative = [&](double h) { // integral from -infinity to h
        const double u = std::clamp((h - p.ozoneCenterAltitude) / p.ozoneHalfWidth, -1.0, 1.0);
        const double area = u <= 0.0 ? 0.5 * (1.0 + u) * (1.0 + u) : 1.0 - 0.5 * (1.0 - u) * (1.0 - u);
        return area * p.ozoneHalfWidth;
    };
    return cumulative(h1) - cumulative(h0);
}

// exp(-optical depth) straight up from altitude h0 to the top, in closed form.
glm::dvec3 verticalTransmittance(const AtmosphereParams& p, double h0) {
    const double top = p.topRadius - p.bottomRadius;
    const glm::dvec3 tau = p.rayleighScattering * exponentialColumn(h0, top, p.rayleighScaleHeight) +
                           p.mieExtinction * exponentialColumn(h0, top, p.mieScaleHeight) +
                           p.ozoneAbsorption * tentColumn(p, h0, top);
    return glm::exp(-tau);
}

// Midpoint rule with `steps` uniform steps of f(t) over [0, length]: the test's own quadrature.
template <class F>
auto bruteForce(double length, int steps, F f) {
    const double h = length / steps;
    decltype(f(0.0)) sum = f(0.5 * h) * 0.0;
    for (int i = 0; i < steps; ++i) sum += f((i + 0.5) * h);
    return sum * h;
}

double maxRelativeError(glm::dvec3 value, glm::dvec3 expected) {
    const glm::dvec3 e = glm::abs(value - expected) / glm::abs(expected);
    return std::max({e.x, e.y, e.z});
}

TEST(AtmosphereParamsTest, DefaultsAreValidAndBadValuesAreRejectedWithAReason) {
    std::string why;
    EXPECT_TRUE(AtmosphereParams{}.valid(&why)) << why;
    const auto rejects = [](auto edit, const char* word) {
        AtmosphereParams p;
        edit(p);
        std::string reason;
        EXPECT_FALSE(p.valid(&reason)) << word;
        EXPECT_NE(reason.find(word), std::string::npos) << reason;
        Result<AtmosphereReference> r = AtmosphereReference::create(p);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().message, reason);
    };
    rejects([](AtmosphereParams& p) { p.topRadius = p.bottomRadius; }, "topRadius");
    rejects([](AtmosphereParams& p) { p.bottomRadius = -1.0; }, "bottomRadius");
    rejects([](AtmosphereParams& p) { p.rayleighScattering.g = -1e-6; }, "coefficients");
    rejects([](AtmosphereParams& p) { p.ozoneAbsorption.b = -1e-9; }, "coefficients");
    rejects([](AtmosphereParams& p) { p.mieExtinction = 0.5 * p.mieScattering; }, "mieExtinction");
    rejects([](AtmosphereParams& p) { p.mieAnisotropy = 1.0; }, "mieAnisotropy");
    rejects([](AtmosphereParams& p) { p.mieAnisotropy = -1.5; }, "mieAnisotropy");
    rejects([](AtmosphereParams& p) { p.mieScaleHeight = 0.0; }, "scale heights");
    rejects([](AtmosphereParams& p) { p.ozoneHalfWidth = 0.0; }, "ozoneHalfWidth");
    rejects([](AtmosphereParams& p) { p.groundAlbedo.r = 1.5; }, "groundAlbedo");
    rejects([](AtmosphereParams& p) { p.rayleighScaleHeight = std::nan(""); }, "finite");
    AtmosphereParams bad;
    bad.topRadius = 0.0;
    EXPECT_FALSE(bad.valid()); // no reason asked for
}

TEST(AtmosphereTransmittanceTest, StraightUpMatchesTheClosedForm) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p);
    for (double h0 : {0.0, 1500.0, 12e3, 30e3, 60e3}) {
        const glm::dvec3 pos = positionAtAltitude(p, h0);
        const glm::dvec3 t = atmosphere.transmittance(pos, {0.0, 1.0, 0.0}), expected = verticalTransmittance(p, h0);
        std::printf("h0 %6.0f m: transmittance %.9f %.9f %.9f, relative error %.2e\n", h0, t.x, t.y, t.z,
                    maxRelativeError(t, expected));
        EXPECT_LT(maxRelativeError(t, expected), 1e-7) << h0;
    }
    // The closed form itself: ozone's column is the tent's area, half width * 1.
    EXPECT_NEAR(tentColumn(p, 0.0, 100e3), p.ozoneHalfWidth, 1e-9);
}

TEST(AtmosphereTransmittanceTest, SlantedAndGrazingRaysMatchABruteForceQuadrature) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p);
    for (auto [altitude, elevation] : {std::pair{0.0, 0.0}, {0.0, 5.0}, {2000.0, -1.0}, {30e3, 20.0}}) {
        const glm::dvec3 pos = positionAtAltitude(p, altitude), dir = directionFromElevationAzimuth(elevation, 40.0);
        // Distance to the top sphere along dir (the ray does not hit the ground in these cases).
        const double b = glm::dot(pos, dir), c = glm::dot(pos, pos) - p.topRadius * p.topRadius;
        const double length = -b + std::sqrt(b * b - c);
        const glm::dvec3 tau = bruteForce(length, 400000, [&](double t) {
            return atmosphere.mediumAt(glm::length(pos + t * dir) - p.bottomRadius).extinction;
        });
        const glm::dvec3 t = atmosphere.transmittance(pos, dir);
        std::printf("alt %5.0f elev %5.1f: tau %.6f %.6f %.6f, relative error %.2e\n", altitude, elevation, tau.x, tau.y,
                    tau.z, maxRelativeError(t, glm::exp(-tau)));
        EXPECT_LT(maxRelativeError(t, glm::exp(-tau)), 1e-6);
    }
}

TEST(AtmosphereTransmittanceTest, RaysThatHitTheGroundAreBlackAndRaysThatMissAreClear) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p);
    EXPECT_EQ(atmosphere.transmittance(positionAtAltitude(p, 1000.0), directionFromElevationAzimuth(-10.0, 0.0)),
              glm::dvec3(0.0));
    EXPECT_EQ(atmosphere.transmittance(positionAtAltitude(p, 0.0), {0.0, -1.0, 0.0}), glm::dvec3(0.0));
    EXPECT_EQ(atmosphere.transmittance({0.0, 2.0 * p.topRadius, 0.0}, {0.0, -1.0, 0.0}), glm::dvec3(0.0));
    EXPECT_EQ(atmosphere.transmittance({0.0, 2.0 * p.topRadius, 0.0}, {1.0, 0.0, 0.0}), glm::dvec3(1.0));
    // Just above the horizon from the ground: long, but it clears the planet.
    const glm::dvec3 grazing = atmosphere.transmittance(positionAtAltitude(p, 0.0), directionFromElevationAzimuth(0.01, 0.0));
    EXPECT_GT(grazing.r, 0.0);
    EXPECT_LT(grazing.b, grazing.r);
}

TEST(AtmospherePhaseTest, PhaseFunctionsIntegrateToOneOverTheSphere) {
    const auto sphereIntegral = [](auto phase) {
        return 2.0 * kPiD * bruteForce(2.0, 200000, [&](double t) { return phase(t - 1.0); });
    };
    EXPECT_NEAR(sphereIntegral(rayleighPhase), 1.0, 1e-9);
    for (double g : {0.0, 0.5, 0.8, -0.7, 0.9}) {
        EXPECT_NEAR(sphereIntegral([g](double c) { return cornetteShanksPhase(c, g); }), 1.0, 1e-6) << g;
        EXPECT_NEAR(sphereIntegral([g](double c) { return henyeyGreensteinPhase(c, g); }), 1.0, 1e-6) << g;
        // Henyey-Greenstein's mean cosine is g.
        EXPECT_NEAR(sphereIntegral([g](double c) { return c * henyeyGreensteinPhase(c, g); }), g, 1e-6) << g;
    }
    // Cornette-Shanks with g = 0 is the Rayleigh phase function.
    for (double c : {-1.0, -0.3, 0.2, 1.0}) EXPECT_NEAR(cornetteShanksPhase(c, 0.0), rayleighPhase(c), 1e-15);
}

// The path tracer's direction proposal: a normalised density that its samples follow, so that
// phase / pdf averages to the phase function's integral, 1.
TEST(AtmospherePhaseTest, ScatteringDirectionSamplesFollowTheirPdf) {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.2, -0.5, 0.8));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (auto [pRayleigh, g] : {std::pair{0.7, 0.8}, {0.2, 0.8}, {0.5, -0.4}}) {
        EXPECT_NEAR(2.0 * kPiD * bruteForce(2.0, 200000, [&](double t) { return scatteringDirectionPdf(t - 1.0, pRayleigh, g); }),
                    1.0, 1e-6);
        const int n = 200000, bins = 8;
        int histogram[bins] = {};
        double sumR = 0.0, sumM = 0.0, sumM2 = 0.0;
        for (int i = 0; i < n; ++i) {
            const ScatteringSample s = sampleScatteringDirection(dir, pRayleigh, g, uniform(rng), uniform(rng), uniform(rng));
            const double c = glm::dot(dir, s.direction);
            EXPECT_NEAR(glm::length(s.direction), 1.0, 1e-12);
            EXPECT_NEAR(s.pdf, scatteringDirectionPdf(c, pRayleigh, g), 1e-9 * s.pdf);
            histogram[std::min(bins - 1, int((c + 1.0) * 0.5 * bins))]++;
            sumR += rayleighPhase(c) / s.pdf;
            const double m = cornetteShanksPhase(c, g) / s.pdf;
            sumM += m;
            sumM2 += m * m;
        }
        const double meanM = sumM / n, seM = std::sqrt((sumM2 / n - meanM * meanM) / n);
        EXPECT_NEAR(sumR / n, 1.0, 0.01);
        EXPECT_NEAR(meanM, 1.0, 4.0 * seM + 1e-4) << pRayleigh << " " << g;
        for (int b = 0; b < bins; ++b) {
            const double lo = -1.0 + 2.0 * b / bins;
            const double expected = n * 2.0 * kPiD * bruteForce(2.0 / bins, 2000, [&](double t) {
                return scatteringDirectionPdf(lo + t, pRayleigh, g);
            });
            EXPECT_NEAR(histogram[b], expected, 4.0 * std::sqrt(expected) + 1.0) << b;
        }
    }
}

TEST(AtmosphereSingleScatteringTest, OpticallyThinAtmosphereMatchesTheFirstOrderFormula) {
    // Coefficients times 1e-4: every transmittance is 1 - O(tau), so single scattering is the
    // column of scattering coefficient times phase (plus the ground, albedo / pi * cos) to a
    // relative O(tau): 1e-4 vertically, 1e-3 along the horizon (blue tau 9.9e-4 there).
    const AtmosphereParams p = scaled(AtmosphereParams{}, 1e-4);
    const AtmosphereReference atmosphere = make(p);
    const double top = p.topRadius - p.bottomRadius, tolerance = 2e-4;
    const glm::dvec3 sun = directionFromElevationAzimuth(30.0, 0.0);
    const auto firstOrder = [&](double cosTheta, double rayleighColumn, double mieColumn) {
        return p.rayleighScattering * rayleighColumn * rayleighPhase(cosTheta) +
               p.mieScattering * mieColumn * cornetteShanksPhase(cosTheta, p.mieAnisotropy);
    };
    {   // zenith from the ground: closed-form columns
        const glm::dvec3 expected = firstOrder(0.5, exponentialColumn(0.0, top, p.rayleighScaleHeight),
                                               exponentialColumn(0.0, top, p.mieScaleHeight));
        const glm::dvec3 l = atmosphere.singleScattering(positionAtAltitude(p, 0.0), {0.0, 1.0, 0.0}, sun);
        std::printf("thin zenith: relative error %.2e\n", maxRelativeError(l, expected));
        EXPECT_LT(maxRelativeError(l, expected), tolerance);
    }
    {   // nadir from 1 km: the lit ground and the 1 km column below the camera
        const glm::dvec3 expected = firstOrder(-0.5, exponentialColumn(0.0, 1000.0, p.rayleighScaleHeight),
                                               exponentialColumn(0.0, 1000.0, p.mieScaleHeight)) +
                                    p.groundAlbedo / kPiD * 0.5;
        const glm::dvec3 l = atmosphere.singleScattering(positionAtAltitude(p, 1000.0), {0.0, -1.0, 0.0}, sun);
        std::printf("thin nadir: relative error %.2e\n", maxRelativeError(l, expected));
        EXPECT_LT(maxRelativeError(l, expected), tolerance);
    }
    {   // along the horizon, 90 degrees from the sun: columns by the test's own quadrature
        const glm::dvec3 pos = positionAtAltitude(p, 0.0), dir = directionFromElevationAzimuth(0.0, 90.0);
        const double length = std::sqrt(p.topRadius * p.topRadius - p.bottomRadius * p.bottomRadius);
        const auto column = [&](double scaleHeight) {
            return bruteForce(length, 400000, [&](double t) {
                return std::exp(-(glm::length(pos + t * dir) - p.bottomRadius) / scaleHeight);
            });
        };
        const glm::dvec3 expected = firstOrder(0.0, column(p.rayleighScaleHeight), column(p.mieScaleHeight));
        const glm::dvec3 l = atmosphere.singleScattering(pos, dir, sun);
        std::printf("thin horizon: %.6e %.6e %.6e, relative error %.2e\n", l.x, l.y, l.z, maxRelativeError(l, expected));
        EXPECT_LT(maxRelativeError(l, expected), 1e-3);
    }
}

TEST(AtmosphereSingleScatteringTest, ZenithIsBlueAndTheSunsetHorizonIsRed) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p);
    const glm::dvec3 ground = positionAtAltitude(p, 0.0);
    const glm::dvec3 zenith = atmosphere.singleScattering(ground, {0.0, 1.0, 0.0}, directionFromElevationAzimuth(60.0, 0.0));
    std::printf("zenith at noon %.4e %.4e %.4e\n", zenith.x, zenith.y, zenith.z);
    EXPECT_GT(zenith.b, zenith.g);
    EXPECT_GT(zenith.g, zenith.r);
    const glm::dvec3 view = directionFromElevationAzimuth(2.0, 0.0);
    const glm::dvec3 noon = atmosphere.singleScattering(ground, view, directionFromElevationAzimuth(60.0, 0.0));
    const glm::dvec3 sunset = atmosphere.singleScattering(ground, view, directionFromElevationAzimuth(1.0, 0.0));
    std::printf("horizon r/b: noon %.3f, sunset %.3f\n", noon.r / noon.b, sunset.r / sunset.b);
    EXPECT_GT(sunset.r / sunset.b, 2.0 * noon.r / noon.b);
    EXPECT_GT(sunset.r, sunset.b);
}

TEST(AtmosphereSingleScatteringTest, SunEighteenDegreesBelowTheHorizonGivesNight) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p, {.stepsPerSegment = 16});
    const glm::dvec3 ground = positionAtAltitude(p, 0.0);
    const double noon = atmosphere.singleScattering(ground, {0.0, 1.0, 0.0}, directionFromElevationAzimuth(60.0, 0.0)).b;
    const glm::dvec3 night = directionFromElevationAzimuth(-18.0, 0.0);
    // The zenith column and the ground lie wholly in the Earth's shadow.
    EXPECT_EQ(atmosphere.singleScattering(ground, {0.0, 1.0, 0.0}, night), glm::dvec3(0.0));
    EXPECT_EQ(atmosphere.singleScattering(positionAtAltitude(p, 1000.0), {0.0, -1.0, 0.0}, night), glm::dvec3(0.0));
    // Elsewhere only the thin top of the atmosphere towards the sun is still lit.
    double worst = 0.0;
    for (double elevation : {0.5, 5.0, 20.0, 45.0})
        for (double azimuth : {0.0, 45.0, 90.0, 180.0}) {
            const glm::dvec3 l = atmosphere.singleScattering(ground, directionFromElevationAzimuth(elevation, azimuth), night);
            worst = std::max(worst, std::max({l.x, l.y, l.z}) / noon);
        }
    std::printf("brightest night sky / noon zenith: %.2e\n", worst);
    EXPECT_LT(worst, 1e-3);
}

TEST(AtmosphereSingleScatteringTest, ACameraInSpaceSeesWhatTheTopOfTheAtmosphereSees) {
    const AtmosphereParams p;
    const AtmosphereReference atmosphere = make(p);
    const glm::dvec3 sun = directionFromElevationAzimuth(25.0, 0.0);
    const glm::dvec3 space = positionAtAltitude(p, 1000e3), dir = glm::normalize(glm::dvec3(0.3, -1.0, 0.1));
    // Where the ray enters the atmosphere: nothing lies between there and the camera.
    const double b = glm::dot(space, dir), c = glm::dot(space, space) - p.topRadius * p.topRadius;
    const glm::dvec3 entry = space + (-b - std::sqrt(b * b - c)) * dir;
    const glm::dvec3 far = atmosphere.singleScattering(space, dir, sun), near = atmosphere.singleScattering(entry, dir, sun);
    EXPECT_GT(far.b, 0.0);
    EXPECT_LT(maxRelativeError(far, near), 1e-9);
    // A ray that passes the planet by sees black.
    EXPECT_EQ(atmosphere.singleScattering(space, {1.0, 0.0, 0.0}, sun), glm::dvec3(0.0));
}

} // namespace
} // namespace penumbra
