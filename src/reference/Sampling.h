// SPDX-License-Identifier: MIT
#pragma once
// Random numbers and direction sampling for the path tracer.
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace penumbra {

inline constexpr float kPi = 3.14159265358979323846f;

// Counter-based stream: the k-th number of (seed, pixel, sample) is a hash of those four values
// alone, so an image does not depend on which thread traces which pixel, or in what order.
class SampleStream {
public:
    SampleStream(uint64_t seed, uint64_t pixel, uint32_t sample)
        : mKey(mix(seed ^ mix(pixel * 0x9E3779B97F4A7C15ull + sample))) {}

    // Uniform in [0, 1), 24 bits.
    float next() { return float(mix(mKey + 0xD1B54A32D192ED03ull * ++mDimension) >> 40) * 0x1p-24f; }
    glm::vec2 next2() {
        const float a = next();
        return {a, next()};
    }
    // A 64-bit hash of (seed, pixel, sample, salt) that leaves the stream where it is.
    uint64_t key(uint64_t salt) const { return mix(mKey ^ mix(salt + 0x632BE59BD9B4E019ull)); }

private:
    // 64-bit finaliser (xor-shift-multiply), a bijection with full avalanche.
    static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    uint64_t mKey;
    uint64_t mDimension = 0;
};

// Orthonormal basis (t, b, n) around unit n (Duff et al. 2017), valid for every unit n.
struct Frame {
    glm::vec3 t, b, n;

    explicit Frame(glm::vec3 normal) : n(normal) {
        const float s = std::copysign(1.0f, n.z);
        const float a = -1.0f / (s + n.z);
        const float c = n.x * n.y * a;
        t = {1.0f + s * n.x * n.x * a, s * c, -s * n.x};
        b = {c, s + n.y * n.y * a, -n.y};
    }
    glm::vec3 toWorld(glm::vec3 local) const { return local.x * t + local.y * b + local.z * n; }
};

// Cosine-weighted direction about +z: pdf cos(theta) / pi.
inline glm::vec3 sampleCosineHemisphere(glm::vec2 u) {
    const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x))};
}

// Uniform direction in the cone about +z whose half-angle has 1 - cos = oneMinusCosMax (passed
// that way so tiny cones keep their precision): pdf 1 / (2 pi oneMinusCosMax).
inline glm::vec3 sampleUniformCone(glm::vec2 u, float oneMinusCosMax) {
    const float oneMinusCos = u.x * oneMinusCosMax;
    const float sinTheta = std::sqrt(std::max(0.0f, oneMinusCos * (2.0f - oneMinusCos)));
    const float phi = 2.0f * kPi * u.y;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), 1.0f - oneMinusCos};
}

// Multiple importance sampling weight of strategy a against b, power heuristic (beta = 2).
inline float powerHeuristic(float pdfA, float pdfB) {
    const float a = pdfA * pdfA, b = pdfB * pdfB;
    return a + b > 0.0f ? a / (a + b) : 0.0f;
}

inline float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

} // namespace penumbra
