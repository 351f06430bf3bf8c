// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/MeshData.h"

#include <cstddef>

namespace penumbra {

// Repairs for untrusted triangle meshes (indices must already be in range). Each returns how
// many items it changed so that callers can warn.

// Removes triangles that use a vertex with a non-finite position; when any vertex position is
// non-finite, also removes every vertex no remaining triangle uses. Returns triangles removed.
size_t dropNonFiniteTriangles(MeshData& mesh);

struct NormalRepair {
    size_t regenerated = 0;  // non-finite or (near) zero length: replaced by generateNormals'
    size_t renormalized = 0; // finite but not unit length: normalized
};
NormalRepair repairNormals(MeshData& mesh);

// Replaces non-finite texture coordinates with 0.
size_t repairUvs(MeshData& mesh);

// Regenerates (generateTangents) tangents whose xyz is non-finite or near zero; normalizes the
// rest and snaps w to +-1. Returns the number changed.
size_t repairTangents(MeshData& mesh);

// Last line of defence after generation (huge coordinates can overflow cross products):
// non-finite normals become +Y, non-finite tangents become perpendicular to the normal.
size_t replaceNonFinite(MeshData& mesh);

} // namespace penumbra
