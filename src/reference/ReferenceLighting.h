// SPDX-License-Identifier: MIT
#pragma once
// The lighting model written from its definitions (not translated from the shaders, which are
// what the reference checks).
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {

// Light reaching a surface from one direction: diffuse albedo * N.L plus, where N.L > 0,
// specular * max(N.H, 0)^shininess with H = normalize(L + V). n, toLight, toViewer are unit.
inline glm::vec3 blinnPhongDirect(glm::vec3 n, glm::vec3 toLight, glm::vec3 toViewer, const ReferenceMaterial& m) {
    const float ndl = std::max(glm::dot(n, toLight), 0.0f);
    if (ndl <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 h = glm::normalize(toLight + toViewer);
    const float spec = m.specular * std::pow(std::max(glm::dot(n, h), 0.0f), m.shininess);
    return m.albedo * ndl + glm::vec3(spec);
}

// Smooth window falloff: clamp(1 - (d / range)^4, 0, 1)^2 / (d^2 + 1); 0 for range <= 0.
inline float pointAttenuation(float distance, float range) {
    if (!(range > 0.0f)) return 0.0f;
    const float r = distance / range;
    const float window = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    return window * window / (distance * distance + 1.0f);
}

// Hermite smoothstep(cosOuter, cosInner, cos of the angle off the axis); a hard edge at cosOuter
// when the cones coincide or are given the wrong way round.
inline float spotCone(const SpotLight& light, glm::vec3 toLight) {
    const float c = glm::dot(light.direction, -toLight);
    if (!(light.cosInner > light.cosOuter)) return c >= light.cosOuter ? 1.0f : 0.0f;
    const float x = std::clamp((c - light.cosOuter) / (light.cosInner - light.cosOuter), 0.0f, 1.0f);
    return x * x * (3.0f - 2.0f * x);
}

} // namespace penumbra
