// SPDX-License-Identifier: MIT
#include "penumbra/core/MeshData.h"

namespace penumbra {

void MeshData::computeBounds() {
    if (vertices.empty()) {
        boundsMin = boundsMax = glm::vec3(0.0f);
        return;
    }
    boundsMin = boundsMax = vertices.front().position;
    for (const Vertex& v : vertices) {
        boundsMin = glm::min(boundsMin, v.position);
        boundsMax = glm::max(boundsMax, v.position);
    }
}

} // namespace penumbra
