// SPDX-License-Identifier: MIT
#include "penumbra/core/Gerstner.h"

#include <gtest/gtest.h>

#include <cmath>

namespace penumbra {
namespace {

WaterSettings oneWave(float amplitude, float wavelength, float q) {
    WaterSettings w;
    w.waveCount = 1;
    w.steepness = 1.0f;
    w.clampSteepness = false;
    w.waves[0] = {amplitude, wavelength, 0.0f, 2.0f, q};
    return w;
}

TEST(Gerstner, SingleWaveMatchesTheClosedForm) {
    // Q k A = 0.7: the wave's steepness share with a global steepness of 1 and one wave.
    const WaterSettings w = oneWave(0.5f, 8.0f, 0.7f);
    const float k = 2.0f * float(M_PI) / 8.0f;
    const float q = 0.7f / (k * 0.5f);
    for (float x : {-3.0f, 0.0f, 1.7f})
        for (float t : {0.0f, 0.9f}) {
            const float th = k * x + 2.0f * k * t;
            const glm::vec3 p = gerstnerPosition(w, {x, 2.0f}, t);
            EXPECT_NEAR(p.x, x + q * 0.5f * std::cos(th), 1e-5f);
            EXPECT_NEAR(p.y, 0.5f * std::sin(th), 1e-5f);
            EXPECT_NEAR(p.z, 2.0f, 1e-6f);
        }
}

TEST(Gerstner, ZeroAmplitudeIsFlat) {
    WaterSettings w;
    for (auto& wave : w.waves) wave.amplitude = 0.0f;
    const glm::vec3 p = gerstnerPosition(w, {1.0f, 2.0f}, 3.0f);
    EXPECT_EQ(p, glm::vec3(1.0f, 0.0f, 2.0f));
    EXPECT_NEAR(gerstnerNormal(w, {1.0f, 2.0f}, 3.0f).y, 1.0f, 1e-6f);
}

TEST(Gerstner, NormalEqualsTheCrossProductOfNumericalDerivatives) {
    WaterSettings w; // the default four waves
    const float h = 1e-3f;
    for (glm::vec2 xz : {glm::vec2(0.3f, -1.2f), glm::vec2(4.0f, 2.5f), glm::vec2(-7.0f, 0.1f)}) {
        const glm::vec3 dx = (gerstnerPosition(w, xz + glm::vec2(h, 0), 1.0f) - gerstnerPosition(w, xz - glm::vec2(h, 0), 1.0f)) / (2 * h);
        const glm::vec3 dz = (gerstnerPosition(w, xz + glm::vec2(0, h), 1.0f) - gerstnerPosition(w, xz - glm::vec2(0, h), 1.0f)) / (2 * h);
        const glm::vec3 numeric = glm::normalize(glm::cross(dz, dx));
        const glm::vec3 analytic = gerstnerNormal(w, xz, 1.0f);
        EXPECT_NEAR(glm::dot(numeric, analytic), 1.0f, 1e-4f);
    }
}

// Fraction of a grid of surface points whose horizontal Jacobian is <= 0 (the surface loops).
double foldedFraction(const WaterSettings& w) {
    int folded = 0, total = 0;
    for (float x = -20.0f; x <= 20.0f; x += 0.1f)
        for (float z = -20.0f; z <= 20.0f; z += 0.5f, ++total) folded += gerstnerJacobian(w, {x, z}, 0.7f) <= 0.0f;
    return double(folded) / total;
}

TEST(Gerstner, TheClampKeepsTheSurfaceFromFoldingAtAnySteepness) {
    WaterSettings w;
    for (float s : {1.0f, 1.5f, 3.0f}) {
        w.steepness = s;
        w.clampSteepness = true;
        int n = 0;
        const auto terms = gerstnerTerms(w, n);
        float sum = 0.0f;
        for (int i = 0; i < n; ++i) sum += terms[size_t(i)].q * terms[size_t(i)].wavenumber * terms[size_t(i)].amplitude;
        EXPECT_LE(sum, 1.0f + 1e-5f);
        EXPECT_EQ(foldedFraction(w), 0.0) << "steepness " << s;
    }
    // One wave with Q k A = 1.5 loops without the clamp (so this test can fail) and not with it.
    WaterSettings steep = oneWave(0.5f, 8.0f, 1.5f);
    EXPECT_GT(foldedFraction(steep), 0.0);
    steep.clampSteepness = true;
    EXPECT_EQ(foldedFraction(steep), 0.0);
}

} // namespace
} // namespace penumbra
