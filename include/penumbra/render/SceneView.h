// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ResourceHandles.h"

#include <glm/glm.hpp>

#include <vector>

namespace penumbra {

struct DrawItem {
    MeshHandle mesh;
    MaterialHandle material;
    glm::mat4 world{1.0f};
    bool castShadows = true;
};

// A point light, or a spot light when `spot` is set. Radiance at distance d is
// radiance * clamp(1 - (d / range)^4, 0, 1)^2 / (d^2 + 1), times for spots
// smoothstep(cosOuter, cosInner, dot(direction, -toLight)).
struct LocalLight {
    glm::vec3 position{0.0f};
    float range = 10.0f;
    glm::vec3 radiance{1.0f}; // colour * intensity
    bool spot = false;
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // unit, the way a spot shines
    float cosInner = 0.95f;
    float cosOuter = 0.9f;
};

// How much of the sun is above the horizon, from the sine of its elevation (the y of the unit
// direction toward it): 1 from about +1.1 degrees up, 0 from about -2.9 degrees down, smooth
// between. Direct sunlight and the sky's sun disc both fade with it.
inline float sunAboveHorizon(float toSunY) {
    const float t = glm::clamp((toSunY + 0.05f) / 0.07f, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// What one frame draws, extracted from the HierarchyContext; the renderer keeps no scene state.
struct SceneView {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f}; // Vulkan clip space: depth 0..1, Y flipped
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 sunDirection{0.0f, 1.0f, 0.0f}; // toward the sun
    glm::vec3 sunColor{1.0f};
    float sunIntensity = 1.0f; // direct light, already faded by sunAboveHorizon
    float sunLightIntensity = 1.0f; // the sun light's own intensity, before the fade (what lights the sky)
    float nearPlane = 0.05f; // of proj
    float farPlane = 500.0f;
    std::vector<DrawItem> draws;
    std::vector<LocalLight> lights;
    glm::vec3 boundsMin{0.0f}; // world bounds of the shadow casters and receivers
    glm::vec3 boundsMax{0.0f};
    double time = 0.0;
    // Shadow cascades are fitted as if the camera stood this far from cameraPosition (world): 0 in
    // use; the shimmer measurement moves the fit alone, so pixels see the same points throughout.
    glm::vec3 cascadeFitShift{0.0f};
};

} // namespace penumbra
