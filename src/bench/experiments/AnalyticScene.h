// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <optional>

namespace penumbra {

// Closed-form geometry for the bench's shadow references: rays against an axis-aligned box and
// the plane y = 0, and camera rays through pixel centres (Vulkan conventions: row 0 at the top).
struct BenchRay {
    glm::vec3 origin, direction;
};

BenchRay pixelRay(const glm::mat4& invViewProj, uint32_t x, uint32_t y, uint32_t width, uint32_t height);
std::optional<float> hitBox(const BenchRay& ray, glm::vec3 boxMin, glm::vec3 boxMax);
std::optional<float> hitGround(const BenchRay& ray);

} // namespace penumbra
