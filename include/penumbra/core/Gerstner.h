// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <array>

namespace penumbra {

inline constexpr int kMaxGerstnerWaves = 64;
inline constexpr int kTunedGerstnerWaves = 8; // the hand-set defaults; the rest follow a spectrum

struct GerstnerWave {
    float amplitude = 0.1f;    // metres
    float wavelength = 4.0f;   // metres
    float directionDeg = 0.0f; // travel direction in the XZ plane, 0 = +X, 90 = +Z
    float speed = 1.0f;        // phase speed, metres per second
    float steepness = 1.0f;    // share of the global steepness, 0..1 (more for study)
};

// Eight hand-set waves, then shorter ones: wavelength x0.8 each, amplitude 3% of the
// wavelength, directions spread by the golden angle, deep-water phase speed sqrt(g L / 2 pi).
std::array<GerstnerWave, kMaxGerstnerWaves> defaultGerstnerWaves();

struct WaterSettings {
    bool enabled = true;
    int waveCount = 4;
    // Global steepness Q: each wave gets Q_i = Q * steepness_i / (w_i A_i N), so 1 is the looping
    // limit when every wave's share is 1; above it the surface folds unless clamped.
    float steepness = 0.6f;
    bool clampSteepness = true;  // keep sum(Q_i * w_i * A_i) <= 1 so the surface never loops
    std::array<GerstnerWave, kMaxGerstnerWaves> waves = defaultGerstnerWaves();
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
