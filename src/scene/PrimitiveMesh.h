// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/MeshData.h"
#include "penumbra/core/SceneDescription.h"

#include <string>

namespace penumbra {

// The mesh a primitive description stands for (hierarchy/Primitives.h).
MeshData buildPrimitiveMesh(const PrimitiveDescription& primitive);
// A heightmap primitive's height at u, v in [0,1]: heightScale * height function.
float primitiveHeight(const PrimitiveDescription& primitive, float u, float v);
// Equal for equal descriptions (exact: floats compared bit for bit), so meshes can be shared.
std::string primitiveKey(const PrimitiveDescription& primitive);

} // namespace penumbra
