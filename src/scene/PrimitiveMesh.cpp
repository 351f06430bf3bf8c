// SPDX-License-Identifier: MIT
#include "scene/PrimitiveMesh.h"

#include "penumbra/hierarchy/Primitives.h"

#include <cmath>
#include <cstdio>

namespace penumbra {

float primitiveHeight(const PrimitiveDescription& primitive, float u, float v) {
    float h = 0.0f;
    if (primitive.height.name == "waves") {
        for (const HeightWave& w : primitive.height.waves)
            h += w.amplitude * std::sin(w.sinFrequency.x * u + w.sinFrequency.y * v) *
                 std::cos(w.cosFrequency.x * u + w.cosFrequency.y * v);
    }
    return primitive.heightScale * h;
}

MeshData buildPrimitiveMesh(const PrimitiveDescription& p) {
    switch (p.kind) {
    case PrimitiveKind::Cube: return makeCube(p.size);
    case PrimitiveKind::Sphere: return makeUvSphere(p.radius, p.segments, p.rings);
    case PrimitiveKind::Plane: return makePlane(p.sizeX, p.sizeZ, p.subdivisions);
    case PrimitiveKind::Quad: return makeQuad(p.sizeX, p.sizeY);
    case PrimitiveKind::Heightmap:
        return makeHeightmapGrid(p.cellsX, p.cellsZ, p.sizeX, p.sizeZ,
                                 [&p](float u, float v) { return primitiveHeight(p, u, v); });
    }
    return {};
}

std::string primitiveKey(const PrimitiveDescription& p) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%d|%a|%a|%u|%u|%a|%a|%a|%u|%u|%u|%a|", int(p.kind), double(p.size),
                  double(p.radius), p.segments, p.rings, double(p.sizeX), double(p.sizeY), double(p.sizeZ),
                  p.subdivisions, p.cellsX, p.cellsZ, double(p.heightScale));
    std::string key = buffer + p.height.name;
    for (const HeightWave& w : p.height.waves) {
        std::snprintf(buffer, sizeof buffer, "|%a,%a,%a,%a,%a", double(w.amplitude), double(w.sinFrequency.x),
                      double(w.sinFrequency.y), double(w.cosFrequency.x), double(w.cosFrequency.y));
        key += buffer;
    }
    return key;
}

} // namespace penumbra
