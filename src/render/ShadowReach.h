// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra {

class ResourceManager;

// Which shadow casters can change what the camera sees. A receiver outside the map's box reads
// "lit" whatever the map holds (its sides clamp to the border's depth 1, beyond the far plane and
// before the near plane the comparison passes), so only the visible receivers inside it matter:
// R = the view frustum clipped to the map's box (or to a box known to hold every receiver). Each of them looks the map up within `margin`
// of its own light-space position (normal offset, filter footprint). A caster can reach one only
// if its light-space box overlaps R's, grown by that margin, across the light (x, y): the caster
// swept along the light to the map's far plane meets R. With `depthTest`, also only if it is not
// entirely farther from the sun than all of R (a receiver in front of a caster compares lit with
// and without it; not for filters that raise the reference depth, PCSS's receiver-plane slope).
// Conservative: R's bounds are a light-space box, so a caster may be kept that casts nowhere seen.
class ShadowReach {
public:
    // viewProj: the camera's view-projection, lightViewProj: the map's (orthographic), both in the
    // space the caster boxes are given in. margin: light-space NDC units along x, y and z (0..1).
    // receiversMin/Max: a box that holds every receiver (the scene's bounds where no vertex
    // shader moves vertices outside them); without it, the map's box.
    ShadowReach(const glm::mat4& viewProj, const glm::mat4& lightViewProj, glm::vec3 margin, bool depthTest,
                const glm::vec3* receiversMin = nullptr, const glm::vec3* receiversMax = nullptr);
    bool reaches(glm::vec3 boxMin, glm::vec3 boxMax) const;
    bool empty() const { return mEmpty; }

private:
    glm::mat4 mLight;
    glm::vec3 mLo{0.0f}, mHi{0.0f};
    bool mEmpty = true;
    bool mDepthTest = false;
};

// The casters (castShadows items of `view`) to draw, with `reach` or all of them without it.
struct CasterSelection {
    std::vector<const DrawItem*> casters;
    uint32_t culled = 0;
    uint64_t setKey = 0; // identifies the kept set among view.draws when some were culled; else 0
};
CasterSelection selectCasters(const SceneView& view, const ResourceManager& resources, const ShadowReach* reach);

} // namespace penumbra
