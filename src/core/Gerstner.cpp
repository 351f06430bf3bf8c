// SPDX-License-Identifier: MIT
#include "penumbra/core/Gerstner.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

std::array<GerstnerWave, kMaxGerstnerWaves> defaultGerstnerWaves() {
    std::array<GerstnerWave, kMaxGerstnerWaves> w{{
        {0.30f, 9.0f, 20.0f, 3.2f, 1.0f},
        {0.18f, 5.5f, 70.0f, 2.4f, 1.0f},
        {0.10f, 3.1f, -30.0f, 1.9f, 1.0f},
        {0.05f, 1.7f, 130.0f, 1.4f, 1.0f},
        {0.04f, 1.1f, 200.0f, 1.1f, 1.0f},
        {0.03f, 0.8f, 250.0f, 0.9f, 1.0f},
        {0.02f, 0.6f, 310.0f, 0.8f, 1.0f},
        {0.015f, 0.45f, 160.0f, 0.7f, 1.0f},
    }};
    float wavelength = w[kTunedGerstnerWaves - 1].wavelength;
    for (int i = kTunedGerstnerWaves; i < kMaxGerstnerWaves; ++i) {
        wavelength *= 0.8f;
        w[size_t(i)] = {0.03f * wavelength, wavelength, std::fmod(137.5f * float(i), 360.0f),
                        std::sqrt(9.81f * wavelength / (2.0f * float(M_PI))), 1.0f};
    }
    return w;
}

std::array<GerstnerTerm, kMaxGerstnerWaves> gerstnerTerms(const WaterSettings& water, int& outCount) {
    std::array<GerstnerTerm, kMaxGerstnerWaves> terms{};
    const int n = std::clamp(water.waveCount, 0, kMaxGerstnerWaves);
    float sum = 0.0f;
    for (int i = 0; i < n; ++i) {
        const GerstnerWave& w = water.waves[size_t(i)];
        const float dir = glm::radians(w.directionDeg);
        const float k = 2.0f * float(M_PI) / std::max(w.wavelength, 1e-3f);
        // GPU Gems 1 ch. 1 normalisation: Q_i = Q / (w_i A_i N), so with every per-wave
        // steepness at 1 the global steepness is the sum itself (1 = the looping limit).
        const float qi = w.amplitude > 0.0f ? w.steepness * water.steepness / (k * w.amplitude * float(n)) : 0.0f;
        terms[size_t(i)] = {{std::cos(dir), std::sin(dir)}, w.amplitude, k, w.speed * k, std::max(0.0f, qi)};
        sum += terms[size_t(i)].q * k * w.amplitude;
    }
    // The clamp aims 1% under the looping limit: at exactly 1 the crests become cusps where the
    // Jacobian is 0 and the surface normal is undefined.
    constexpr float kClampedSum = 0.99f;
    if (water.clampSteepness && sum > kClampedSum)
        for (int i = 0; i < n; ++i) terms[size_t(i)].q *= kClampedSum / sum;
    outCount = n;
    return terms;
}

glm::vec3 gerstnerPosition(const WaterSettings& water, glm::vec2 xz, float t) {
    int n = 0;
    const auto terms = gerstnerTerms(water, n);
    glm::vec3 p{xz.x, 0.0f, xz.y};
    for (int i = 0; i < n; ++i) {
        const GerstnerTerm& g = terms[size_t(i)];
        const float th = g.wavenumber * glm::dot(g.direction, xz) + g.phaseRate * t;
        p.x += g.q * g.amplitude * g.direction.x * std::cos(th);
        p.z += g.q * g.amplitude * g.direction.y * std::cos(th);
        p.y += g.amplitude * std::sin(th);
    }
    return p;
}

glm::vec3 gerstnerNormal(const WaterSettings& water, glm::vec2 xz, float t) {
    int n = 0;
    const auto terms = gerstnerTerms(water, n);
    // Partial derivatives of P with respect to x and z, crossed.
    glm::vec3 dx{1, 0, 0}, dz{0, 0, 1};
    for (int i = 0; i < n; ++i) {
        const GerstnerTerm& g = terms[size_t(i)];
        const float th = g.wavenumber * glm::dot(g.direction, xz) + g.phaseRate * t;
        const float wa = g.wavenumber * g.amplitude, s = std::sin(th), c = std::cos(th);
        dx += glm::vec3(-g.q * wa * g.direction.x * g.direction.x * s, wa * g.direction.x * c,
                        -g.q * wa * g.direction.x * g.direction.y * s);
        dz += glm::vec3(-g.q * wa * g.direction.x * g.direction.y * s, wa * g.direction.y * c,
                        -g.q * wa * g.direction.y * g.direction.y * s);
    }
    return glm::normalize(glm::cross(dz, dx));
}

float gerstnerJacobian(const WaterSettings& water, glm::vec2 xz, float t) {
    int n = 0;
    const auto terms = gerstnerTerms(water, n);
    float jxx = 1, jzz = 1, jxz = 0;
    for (int i = 0; i < n; ++i) {
        const GerstnerTerm& g = terms[size_t(i)];
        const float th = g.wavenumber * glm::dot(g.direction, xz) + g.phaseRate * t;
        const float qwas = g.q * g.wavenumber * g.amplitude * std::sin(th);
        jxx -= qwas * g.direction.x * g.direction.x;
        jzz -= qwas * g.direction.y * g.direction.y;
        jxz -= qwas * g.direction.x * g.direction.y;
    }
    return jxx * jzz - jxz * jxz;
}

} // namespace penumbra
