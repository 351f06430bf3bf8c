// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/MeshData.h"

#include <cstdint>
#include <functional>

namespace penumbra {

// Procedural meshes. All have outward unit normals, counter-clockwise front faces seen from
// outside, computed bounds and tangents in the glTF convention: bitangent =
// cross(normal, tangent.xyz) * tangent.w, where tangent points along +u and the bitangent along
// -v (UV origin top-left, v down, as glTF and Vulkan sample images).

// Axis-aligned cube of edge `size` centred at the origin; 4 vertices per face, each face UV [0,1]^2.
MeshData makeCube(float size = 1.0f);
// Sphere centred at the origin; u runs around +Y (u = 0 at +Z), v from the +Y pole (0) to -Y (1).
// segments >= 3, rings >= 2 (smaller values are raised).
MeshData makeUvSphere(float radius = 0.5f, uint32_t segments = 32, uint32_t rings = 16);
// Plane in XZ centred at the origin, normal +Y, subdivisions x subdivisions quads. UV (0,0) at
// (-x, -z), u along +X, v along +Z.
MeshData makePlane(float sizeX, float sizeZ, uint32_t subdivisions = 1);
// Quad in XY centred at the origin facing +Z; UV (0,0) at the top-left (-x, +y).
MeshData makeQuad(float width, float height);
// Grid of cellsX x cellsZ quads spanning sizeX x sizeZ in XZ (centred), vertex height
// height(u, v) with u, v in [0,1] along +X and +Z (UVs as makePlane). Normals come from central
// differences of the sampled heights (one-sided at the border).
MeshData makeHeightmapGrid(uint32_t cellsX, uint32_t cellsZ, float sizeX, float sizeZ,
                           const std::function<float(float u, float v)>& height);
// Grid with one vertex per pixel of a w x h 8-bit image (row 0 at -Z), height =
// gray / 255 * heightScale. Returns an empty mesh when w or h is below 2 or gray is null.
MeshData makeHeightmapFromImage(const uint8_t* gray, uint32_t w, uint32_t h, float sizeX,
                                float sizeZ, float heightScale);

// Area-weighted vertex normals from the triangles (degenerate vertices get +Y).
void generateNormals(MeshData& mesh);
// Tangents from per-triangle UV derivatives, accumulated per vertex, orthogonalised against the
// normal (Gram-Schmidt) with w = handedness in the convention above. Needs valid normals and UVs;
// vertices without usable UVs get an arbitrary tangent perpendicular to the normal.
void generateTangents(MeshData& mesh);

} // namespace penumbra
