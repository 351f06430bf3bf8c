// SPDX-License-Identifier: MIT
#include "bench/experiments/AnalyticScene.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

BenchRay pixelRay(const glm::mat4& inv, uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    const float nx = (float(x) + 0.5f) / float(width) * 2.0f - 1.0f;
    const float ny = (float(y) + 0.5f) / float(height) * 2.0f - 1.0f;
    const glm::vec4 a = inv * glm::vec4(nx, ny, 0.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    return {pa, glm::normalize(pb - pa)};
}

std::optional<float> hitBox(const BenchRay& r, glm::vec3 lo, glm::vec3 hi) {
    float t0 = 0.0f, t1 = 1e30f;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(r.direction[i]) < 1e-12f) {
            if (r.origin[i] < lo[i] || r.origin[i] > hi[i]) return std::nullopt;
            continue;
        }
        float a = (lo[i] - r.origin[i]) / r.direction[i], b = (hi[i] - r.origin[i]) / r.direction[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return std::nullopt;
    }
    return t0 > 1e-5f ? std::optional<float>(t0) : std::optional<float>(t1 > 1e-5f ? t1 : 0.0f);
}

std::optional<float> hitGround(const BenchRay& r) {
    if (std::abs(r.direction.y) < 1e-9f) return std::nullopt;
    const float t = -r.origin.y / r.direction.y;
    return t > 0.0f ? std::optional<float>(t) : std::nullopt;
}

} // namespace penumbra
