// SPDX-License-Identifier: MIT
#include "assets/MeshSanitizer.h"

#include "penumbra/hierarchy/Primitives.h"

#include <cmath>
#include <limits>
#include <vector>

namespace penumbra {
namespace {

constexpr float kUnitTolerance = 1e-3f;
constexpr float kMinLength = 1e-6f;
constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();

bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

glm::vec3 perpendicularTo(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::cross(n, axis);
    const float length = glm::length(t);
    return length > kMinLength && std::isfinite(length) ? t / length : glm::vec3(1, 0, 0);
}

} // namespace

size_t dropNonFiniteTriangles(MeshData& mesh) {
    std::vector<bool> bad(mesh.vertices.size(), false);
    bool anyBad = false;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        bad[i] = !finite(mesh.vertices[i].position);
        anyBad = anyBad || bad[i];
    }
    if (!anyBad) return 0;

    std::vector<uint32_t> kept;
    kept.reserve(mesh.indices.size());
    size_t dropped = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (bad[a] || bad[b] || bad[c]) {
            ++dropped;
            continue;
        }
        kept.insert(kept.end(), {a, b, c});
    }
    std::vector<uint32_t> remap(mesh.vertices.size(), kUnused);
    std::vector<Vertex> vertices;
    for (uint32_t& index : kept) {
        if (remap[index] == kUnused) {
            remap[index] = uint32_t(vertices.size());
            vertices.push_back(mesh.vertices[index]);
        }
        index = remap[index];
    }
    mesh.vertices = std::move(vertices);
    mesh.indices = std::move(kept);
    return dropped;
}

NormalRepair repairNormals(MeshData& mesh) {
    NormalRepair repair;
    std::vector<size_t> bad;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::vec3& n = mesh.vertices[i].normal;
        const float length = finite(n) ? glm::length(n) : 0.0f;
        if (!std::isfinite(length) || length < kMinLength) {
            bad.push_back(i);
        } else if (std::abs(length - 1.0f) > kUnitTolerance) {
            n /= length;
            ++repair.renormalized;
        }
    }
    if (bad.empty()) return repair;
    MeshData generated;
    generated.vertices = mesh.vertices;
    generated.indices = mesh.indices;
    generateNormals(generated);
    for (size_t i : bad) mesh.vertices[i].normal = generated.vertices[i].normal;
    repair.regenerated = bad.size();
    return repair;
}

size_t repairUvs(MeshData& mesh) {
    size_t changed = 0;
    for (Vertex& v : mesh.vertices) {
        if (!finite(v.uv)) {
            v.uv = glm::vec2(0.0f);
            ++changed;
        }
    }
    return changed;
}

size_t repairTangents(MeshData& mesh) {
    std::vector<size_t> bad;
    size_t changed = 0;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::vec4& t = mesh.vertices[i].tangent;
        const glm::vec3 xyz(t);
        const float length = finite(xyz) ? glm::length(xyz) : 0.0f;
        if (!std::isfinite(length) || length < kMinLength) {
            bad.push_back(i);
            continue;
        }
        const float w = t.w < 0.0f ? -1.0f : 1.0f; // NaN w becomes +1
        if (std::abs(length - 1.0f) > kUnitTolerance || t.w != w) {
            t = glm::vec4(xyz / length, w);
            ++changed;
        }
    }
    if (bad.empty()) return changed;
    MeshData generated;
    generated.vertices = mesh.vertices;
    generated.indices = mesh.indices;
    generateTangents(generated);
    for (size_t i : bad) mesh.vertices[i].tangent = generated.vertices[i].tangent;
    return changed + bad.size();
}

size_t replaceNonFinite(MeshData& mesh) {
    size_t changed = 0;
    for (Vertex& v : mesh.vertices) {
        if (!finite(v.normal)) {
            v.normal = glm::vec3(0, 1, 0);
            ++changed;
        }
        if (!finite(v.tangent)) {
            v.tangent = glm::vec4(perpendicularTo(v.normal), 1.0f);
            ++changed;
        }
    }
    return changed;
}

} // namespace penumbra
