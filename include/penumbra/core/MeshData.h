// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra {

// The engine's one vertex layout (matches shaders/scene.vert inputs).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz tangent, w bitangent sign
};
static_assert(sizeof(Vertex) == 48);

// CPU-side triangle mesh, counter-clockwise front faces, indices into vertices.
struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};

    void computeBounds();
};

} // namespace penumbra
