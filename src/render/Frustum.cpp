// SPDX-License-Identifier: MIT
#include "render/Frustum.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

Frustum::Frustum(const glm::mat4& m) {
    const glm::vec4 r0{m[0][0], m[1][0], m[2][0], m[3][0]};
    const glm::vec4 r1{m[0][1], m[1][1], m[2][1], m[3][1]};
    const glm::vec4 r2{m[0][2], m[1][2], m[2][2], m[3][2]};
    const glm::vec4 r3{m[0][3], m[1][3], m[2][3], m[3][3]};
    // -w <= x, y <= w and 0 <= z <= w.
    mPlanes[0] = r3 + r0;
    mPlanes[1] = r3 - r0;
    mPlanes[2] = r3 + r1;
    mPlanes[3] = r3 - r1;
    mPlanes[4] = r2;
    mPlanes[5] = r3 - r2;
}

bool Frustum::intersects(glm::vec3 lo, glm::vec3 hi) const {
    for (const glm::vec4& p : mPlanes) {
        // The box corner furthest along the plane's normal; if even it is behind, all are.
        const glm::vec3 far{p.x >= 0.0f ? hi.x : lo.x, p.y >= 0.0f ? hi.y : lo.y, p.z >= 0.0f ? hi.z : lo.z};
        const float d = p.x * far.x + p.y * far.y + p.z * far.z + p.w;
        // Not "< 0" against a tolerance: rounding must not cull a box that touches the plane.
        if (d < -1e-5f * (std::abs(p.x) + std::abs(p.y) + std::abs(p.z) + std::abs(p.w))) return false;
    }
    return true;
}

void transformBounds(const glm::mat4& world, glm::vec3 lo, glm::vec3 hi, glm::vec3& outLo, glm::vec3& outHi) {
    // Arvo's method: each output axis is the translation plus, per input axis, the smaller or
    // larger of the two products.
    outLo = outHi = glm::vec3(world[3]);
    for (int axis = 0; axis < 3; ++axis)
        for (int row = 0; row < 3; ++row) {
            const float a = world[axis][row] * lo[axis], b = world[axis][row] * hi[axis];
            outLo[row] += std::min(a, b);
            outHi[row] += std::max(a, b);
        }
}

} // namespace penumbra
