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

// What one frame draws, extracted from the HierarchyContext; the renderer keeps no scene state.
struct SceneView {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f}; // Vulkan clip space: depth 0..1, Y flipped
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 sunDirection{0.0f, 1.0f, 0.0f}; // toward the sun
    glm::vec3 sunColor{1.0f};
    float sunIntensity = 1.0f;
    std::vector<DrawItem> draws;
    glm::vec3 boundsMin{0.0f}; // world bounds of the shadow casters and receivers
    glm::vec3 boundsMax{0.0f};
    double time = 0.0;
};

} // namespace penumbra
