// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

namespace penumbra {

// The six planes of a view-projection (Vulkan clip space, depth 0..1), inward-facing, for
// conservative culling: a box is reported outside only when all of it lies beyond one plane, so
// culling never removes a visible pixel (it may keep an invisible box near a frustum corner).
class Frustum {
public:
    explicit Frustum(const glm::mat4& viewProj);
    bool intersects(glm::vec3 boxMin, glm::vec3 boxMax) const;
    // Plane i (left, right, top, bottom, near, far in clip terms): inside where dot(xyz, p) + w >= 0.
    const glm::vec4& plane(int i) const { return mPlanes[i]; }

private:
    glm::vec4 mPlanes[6];
};

// The axis-aligned box of an object-space box placed by `world`.
void transformBounds(const glm::mat4& world, glm::vec3 lo, glm::vec3 hi, glm::vec3& outLo, glm::vec3& outHi);

} // namespace penumbra
