// SPDX-License-Identifier: MIT
#include "penumbra/hierarchy/Primitives.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace penumbra {
namespace {

// Grid of nx * nz vertices (nx, nz >= 2) in XZ, heights row-major with rows along +Z.
MeshData buildGrid(uint32_t nx, uint32_t nz, float sizeX, float sizeZ, const std::vector<float>& heights) {
    MeshData mesh;
    mesh.vertices.reserve(size_t(nx) * nz);
    const float dx = sizeX / float(nx - 1);
    const float dz = sizeZ / float(nz - 1);
    auto heightAt = [&](uint32_t ix, uint32_t iz) { return heights[size_t(iz) * nx + ix]; };
    for (uint32_t iz = 0; iz < nz; ++iz) {
        for (uint32_t ix = 0; ix < nx; ++ix) {
            const uint32_t x0 = ix > 0 ? ix - 1 : ix, x1 = std::min(ix + 1, nx - 1);
            const uint32_t z0 = iz > 0 ? iz - 1 : iz, z1 = std::min(iz + 1, nz - 1);
            const float slopeX = (heightAt(x1, iz) - heightAt(x0, iz)) / (float(x1 - x0) * dx);
            const float slopeZ = (heightAt(ix, z1) - heightAt(ix, z0)) / (float(z1 - z0) * dz);
            Vertex v;
            v.position = {-0.5f * sizeX + float(ix) * dx, heightAt(ix, iz), -0.5f * sizeZ + float(iz) * dz};
            v.normal = glm::normalize(glm::vec3(-slopeX, 1.0f, -slopeZ));
            // (1, slopeX, 0) is already orthogonal to the normal above.
            v.tangent = glm::vec4(glm::normalize(glm::vec3(1.0f, slopeX, 0.0f)), 1.0f);
            v.uv = {float(ix) / float(nx - 1), float(iz) / float(nz - 1)};
            mesh.vertices.push_back(v);
        }
    }
    mesh.indices.reserve(size_t(nx - 1) * (nz - 1) * 6);
    for (uint32_t iz = 0; iz + 1 < nz; ++iz) {
        for (uint32_t ix = 0; ix + 1 < nx; ++ix) {
            const uint32_t a = iz * nx + ix, b = a + nx, c = b + 1, d = a + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    }
    mesh.computeBounds();
    return mesh;
}

glm::vec3 anyPerpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

} // namespace

MeshData makeCube(float size) {
    struct Face {
        glm::vec3 normal, right, up; // cross(right, up) == normal
    };
    static constexpr Face kFaces[] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    static constexpr float kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const float half = 0.5f * size;
    MeshData mesh;
    mesh.vertices.reserve(24);
    mesh.indices.reserve(36);
    for (const Face& face : kFaces) {
        const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
        for (const auto& [s, t] : kCorners) {
            Vertex v;
            v.position = half * (face.normal + s * face.right + t * face.up);
            v.normal = face.normal;
            v.uv = {0.5f * (s + 1.0f), 0.5f * (1.0f - t)};
            v.tangent = glm::vec4(face.right, 1.0f);
            mesh.vertices.push_back(v);
        }
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    mesh.computeBounds();
    return mesh;
}

MeshData makeUvSphere(float radius, uint32_t segments, uint32_t rings) {
    segments = std::max(segments, 3u);
    rings = std::max(rings, 2u);
    MeshData mesh;
    auto addVertex = [&](uint32_t ring, float column) {
        const float theta = glm::pi<float>() * float(ring) / float(rings);
        const float phi = glm::two_pi<float>() * column / float(segments);
        Vertex v;
        const float sinTheta = ring == 0 || ring == rings ? 0.0f : std::sin(theta);
        v.normal = glm::normalize(
            glm::vec3(sinTheta * std::sin(phi), std::cos(theta), sinTheta * std::cos(phi)));
        v.position = radius * v.normal;
        v.uv = {column / float(segments), float(ring) / float(rings)};
        v.tangent = glm::vec4(std::cos(phi), 0.0f, -std::sin(phi), 1.0f);
        mesh.vertices.push_back(v);
    };
    // Each pole gets one vertex per segment, at the segment's mid longitude, so no triangle is
    // degenerate and every vertex is used. Inner rings repeat the first column as the UV seam.
    const uint32_t stride = segments + 1;
    const uint32_t firstRing = segments;
    const uint32_t southPole = firstRing + (rings - 1) * stride;
    mesh.vertices.reserve(size_t(southPole) + segments);
    for (uint32_t j = 0; j < segments; ++j) addVertex(0, float(j) + 0.5f);
    for (uint32_t i = 1; i < rings; ++i)
        for (uint32_t j = 0; j <= segments; ++j) addVertex(i, float(j));
    for (uint32_t j = 0; j < segments; ++j) addVertex(rings, float(j) + 0.5f);

    // Seen from outside, ring i is above ring i + 1 and column j + 1 is right of column j.
    mesh.indices.reserve(size_t(6) * segments * (rings - 1));
    auto ring = [&](uint32_t i) { return firstRing + (i - 1) * stride; };
    for (uint32_t j = 0; j < segments; ++j) {
        const uint32_t b = ring(1) + j;
        mesh.indices.insert(mesh.indices.end(), {j, b, b + 1});
    }
    for (uint32_t i = 1; i + 1 < rings; ++i) {
        for (uint32_t j = 0; j < segments; ++j) {
            const uint32_t a = ring(i) + j, b = ring(i + 1) + j, c = b + 1, d = a + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    }
    for (uint32_t j = 0; j < segments; ++j) {
        const uint32_t a = ring(rings - 1) + j;
        mesh.indices.insert(mesh.indices.end(), {a, southPole + j, a + 1});
    }
    mesh.computeBounds();
    return mesh;
}

MeshData makePlane(float sizeX, float sizeZ, uint32_t subdivisions) {
    const uint32_t n = std::max(subdivisions, 1u) + 1;
    return buildGrid(n, n, sizeX, sizeZ, std::vector<float>(size_t(n) * n, 0.0f));
}

MeshData makeQuad(float width, float height) {
    const float hx = 0.5f * width, hy = 0.5f * height;
    MeshData mesh;
    const glm::vec3 corners[] = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
    const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    for (int i = 0; i < 4; ++i) {
        Vertex v;
        v.position = corners[i];
        v.normal = {0, 0, 1};
        v.uv = uvs[i];
        v.tangent = {1, 0, 0, 1};
        mesh.vertices.push_back(v);
    }
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.computeBounds();
    return mesh;
}

MeshData makeHeightmapGrid(uint32_t cellsX, uint32_t cellsZ, float sizeX, float sizeZ,
                           const std::function<float(float u, float v)>& height) {
    const uint32_t nx = std::max(cellsX, 1u) + 1, nz = std::max(cellsZ, 1u) + 1;
    std::vector<float> heights(size_t(nx) * nz);
    for (uint32_t iz = 0; iz < nz; ++iz)
        for (uint32_t ix = 0; ix < nx; ++ix)
            heights[size_t(iz) * nx + ix] = height(float(ix) / float(nx - 1), float(iz) / float(nz - 1));
    return buildGrid(nx, nz, sizeX, sizeZ, heights);
}

MeshData makeHeightmapFromImage(const uint8_t* gray, uint32_t w, uint32_t h, float sizeX,
                                float sizeZ, float heightScale) {
    if (!gray || w < 2 || h < 2) return {};
    std::vector<float> heights(size_t(w) * h);
    for (size_t i = 0; i < heights.size(); ++i) heights[i] = float(gray[i]) / 255.0f * heightScale;
    return buildGrid(w, h, sizeX, sizeZ, heights);
}

namespace {

// Unit vector along v, or `fallback` when v is shorter than about `tiny` or not finite. Scaled by its largest
// component first: glm::length overflows to infinity for components beyond ~1.8e19, and
// v / infinity is the zero vector (a fuzzed glTF found that).
glm::vec3 safeNormalize(glm::vec3 v, glm::vec3 fallback, float tiny) {
    const float m = std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
    if (!(m > tiny) || !std::isfinite(m)) return fallback;
    const glm::vec3 scaled = v / m;
    return scaled / glm::length(scaled);
}

} // namespace

void generateNormals(MeshData& mesh) {
    std::vector<glm::vec3> sums(mesh.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::vec3& p0 = mesh.vertices[i0].position;
        // The cross product's length is twice the triangle area: the area weight.
        const glm::vec3 n = glm::cross(mesh.vertices[i1].position - p0, mesh.vertices[i2].position - p0);
        sums[i0] += n;
        sums[i1] += n;
        sums[i2] += n;
    }
    for (size_t i = 0; i < sums.size(); ++i) {
        mesh.vertices[i].normal = safeNormalize(sums[i], glm::vec3(0, 1, 0), 1e-20f);
    }
}

void generateTangents(MeshData& mesh) {
    std::vector<glm::vec3> alongU(mesh.vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> alongV(mesh.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const Vertex& v0 = mesh.vertices[idx[0]];
        const glm::vec3 e1 = mesh.vertices[idx[1]].position - v0.position;
        const glm::vec3 e2 = mesh.vertices[idx[2]].position - v0.position;
        const glm::vec2 d1 = mesh.vertices[idx[1]].uv - v0.uv;
        const glm::vec2 d2 = mesh.vertices[idx[2]].uv - v0.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12f) continue;
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
        for (uint32_t i : idx) {
            alongU[i] += dPdu;
            alongV[i] += dPdv;
        }
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::vec3 orthogonal = alongU[i] - v.normal * glm::dot(v.normal, alongU[i]);
        const glm::vec3 tangent = safeNormalize(orthogonal, anyPerpendicular(v.normal), 1e-12f);
        // The bitangent cross(n, t) * w points along -v (image up), hence the inverted test.
        const float w = glm::dot(glm::cross(v.normal, tangent), alongV[i]) > 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(tangent, w);
    }
}

} // namespace penumbra
