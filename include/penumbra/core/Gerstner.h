// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <array>

namespace penumbra {

inline constexpr int kMaxGerstnerWaves = 8;

struct GerstnerWave {
    float amplitude = 0.1f;    // metres
    float wavelength = 4.0f;   // metres
    float directionDeg = 0.0f; // travel direction in the XZ plane, 0 = +X, 90 = +Z
    float speed = 1.0f;        // phase speed, metres per second
    float steepness = 0.5f;    // Q before the global scale and the clamp, 0..1 (can exceed for study)
};

struct WaterSettings {
    bool enabled = true;
    int waveCount = 4;
    float steepness = 0.8f;      // global scale of every wave's Q
    bool clampSteepness = true;  // keep sum(Q_i * w_i * A_i) <= 1 so the surface never loops
    std::array<GerstnerWave, kMaxGerstnerWaves> waves{{
        {0.30f, 9.0f, 20.0f, 3.2f, 0.6f},
        {0.18f, 5.5f, 70.0f, 2.4f, 0.5f},
        {0.10f, 3.1f, -30.0f, 1.9f, 0.5f},
        {0.05f, 1.7f, 130.0f, 1.4f, 0.4f},
        {0.04f, 1.1f, 200.0f, 1.1f, 0.4f},
        {0.03f, 0.8f, 250.0f, 0.9f, 0.3f},
        {0.02f, 0.6f, 310.0f, 0.8f, 0.3f},
        {0.015f, 0.45f, 160.0f, 0.7f, 0.3f},
    }};
    glm::vec3 deepColor{0.01f, 0.05f, 0.08f};
    glm::vec3 shallowColor{0.05f, 0.2f, 0.22f};
    float fresnelF0 = 0.02f;   // water's normal-incidence reflectance
    float sunShininess = 400.0f;
};

// One wave as the shaders use it: direction unit vector, angular wavenumber w = 2 pi / L,
// phase rate = speed * w, and the effective Q after the global scale and the clamp.
struct GerstnerTerm {
    glm::vec2 direction;
    float amplitude;
    float wavenumber;
    float phaseRate;
    float q;
};

// The active waves with their effective steepness. With the clamp on, every Q is scaled down
// together when sum(Q_i * w_i * A_i) would exceed 0.99 (just under the looping limit of 1).
std::array<GerstnerTerm, kMaxGerstnerWaves> gerstnerTerms(const WaterSettings& water, int& outCount);

// Displaced position of the rest point (x, 0, z) at time t (Tessendorf / GPU Gems 1 ch. 1):
// P = (x + sum Q A D.x cos th, sum A sin th, z + sum Q A D.y cos th), th = w (D . xz) + phase t.
glm::vec3 gerstnerPosition(const WaterSettings& water, glm::vec2 xz, float t);
// Analytic unit normal at the same surface point.
glm::vec3 gerstnerNormal(const WaterSettings& water, glm::vec2 xz, float t);
// Determinant of the horizontal displacement's Jacobian; <= 0 means the surface folds over.
float gerstnerJacobian(const WaterSettings& water, glm::vec2 xz, float t);

} // namespace penumbra
