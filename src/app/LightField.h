// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/hierarchy/HierarchyContext.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra {

// The animated point and spot lights of the `lights` demo scene, spread evenly (an R2
// low-discrepancy sequence, so the first n lights of any count are the same) over a square.
// Ranges shrink as 1/sqrt(count) so that about kCoverage lights reach each ground point
// whatever the count: the per-pixel work stays flat while the light count grows, which is what
// light culling is for. Every fourth light is a spot pointing down.
class LightField {
public:
    static constexpr float kCoverage = 6.0f;

    struct Placement {
        glm::vec3 anchor{0.0f}; // centre of the light's circular path
        float range = 1.0f;
        float orbitRadius = 0.0f;
        float angularSpeed = 0.0f; // radians per second
        float phase = 0.0f;
        glm::vec3 color{1.0f};
        bool spot = false;
    };
    static Placement place(uint32_t index, uint32_t count, float halfSize);
    static glm::vec3 position(const Placement& p, double time);

    explicit LightField(float halfSize) : mHalfSize(halfSize) {}
    // Adds or removes light entities until there are `count`, re-ranges them when the count
    // changed, and moves them along their paths when `animate` (else they rest at time 0).
    void update(HierarchyContext& scene, uint32_t count, bool animate, double time);
    void release(HierarchyContext& scene);
    size_t size() const { return mLights.size(); }

private:
    float mHalfSize;
    std::vector<Entity> mLights;
    std::vector<Placement> mPlacements;
};

} // namespace penumbra
