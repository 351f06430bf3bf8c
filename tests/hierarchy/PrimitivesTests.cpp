// SPDX-License-Identifier: MIT
#include "penumbra/hierarchy/Primitives.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace penumbra {
namespace {

void expectVecNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// Invariants every primitive must satisfy; `centre` enables the outward-normal check.
void checkMesh(const MeshData& mesh, std::optional<glm::vec3> centre = std::nullopt) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());

    glm::vec3 lo = mesh.vertices[0].position, hi = lo;
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
        ASSERT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-4f);
        ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
        if (centre) {
            ASSERT_GT(glm::dot(v.normal, v.position - *centre), 0.0f);
        }
    }
    expectVecNear(mesh.boundsMin, lo, 0.0f);
    expectVecNear(mesh.boundsMax, hi, 0.0f);

    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 geometric = glm::cross(b.position - a.position, c.position - a.position);
        ASSERT_GT(glm::length(geometric), 0.0f) << "degenerate triangle " << t / 3;
        for (const Vertex* v : {&a, &b, &c})
            ASSERT_GT(glm::dot(geometric, v->normal), 0.0f) << "clockwise triangle " << t / 3;
    }
}

// generateTangents must reproduce the analytic tangents (same direction and handedness).
void checkTangentsRegenerate(const MeshData& mesh, float minDot) {
    MeshData copy = mesh;
    generateTangents(copy);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec4 expected = mesh.vertices[i].tangent, got = copy.vertices[i].tangent;
        ASSERT_GT(glm::dot(glm::vec3(expected), glm::vec3(got)), minDot) << "vertex " << i;
        ASSERT_EQ(expected.w, got.w) << "vertex " << i;
    }
}

void checkNormalsRegenerate(const MeshData& mesh, float minDot) {
    MeshData copy = mesh;
    generateNormals(copy);
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        ASSERT_GT(glm::dot(mesh.vertices[i].normal, copy.vertices[i].normal), minDot) << "vertex " << i;
}

TEST(Primitives, Cube) {
    const MeshData cube = makeCube(2.0f);
    EXPECT_EQ(cube.vertices.size(), 24u);
    EXPECT_EQ(cube.indices.size(), 36u);
    checkMesh(cube, glm::vec3(0.0f));
    expectVecNear(cube.boundsMin, {-1, -1, -1});
    expectVecNear(cube.boundsMax, {1, 1, 1});
    for (const Vertex& v : cube.vertices) {
        // Face normals: the position's largest axis.
        expectVecNear(v.normal * glm::dot(v.normal, v.position), v.normal);
    }
    checkTangentsRegenerate(cube, 0.9999f);
    checkNormalsRegenerate(cube, 0.9999f);
}

TEST(Primitives, UvSphere) {
    const float radius = 1.5f;
    const MeshData sphere = makeUvSphere(radius, 32, 16);
    EXPECT_EQ(sphere.vertices.size(), 2u * 32u + 15u * 33u);
    EXPECT_EQ(sphere.indices.size(), 6u * 32u * 15u);
    checkMesh(sphere, glm::vec3(0.0f));
    std::vector<bool> used(sphere.vertices.size(), false);
    for (uint32_t i : sphere.indices) used[i] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
    for (const Vertex& v : sphere.vertices) {
        EXPECT_NEAR(glm::length(v.position), radius, 1e-5f);
        expectVecNear(v.normal, v.position / radius, 1e-5f);
    }
    expectVecNear(sphere.boundsMin, glm::vec3(-radius), 1e-5f);
    expectVecNear(sphere.boundsMax, glm::vec3(radius), 1e-5f);
    // Pole and seam vertices see only one side of the surface, hence the looser bound.
    checkTangentsRegenerate(sphere, 0.98f);
    checkNormalsRegenerate(sphere, 0.99f);
}

TEST(Primitives, SphereRaisesTinyCounts) {
    const MeshData sphere = makeUvSphere(1.0f, 1, 1);
    checkMesh(sphere, glm::vec3(0.0f));
}

TEST(Primitives, Plane) {
    const MeshData plane = makePlane(4.0f, 2.0f, 4);
    EXPECT_EQ(plane.vertices.size(), 25u);
    EXPECT_EQ(plane.indices.size(), 4u * 4u * 6u);
    checkMesh(plane);
    for (const Vertex& v : plane.vertices) {
        expectVecNear(v.normal, {0, 1, 0});
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_NEAR(v.uv.x, v.position.x / 4.0f + 0.5f, 1e-6f);
        EXPECT_NEAR(v.uv.y, v.position.z / 2.0f + 0.5f, 1e-6f);
    }
    expectVecNear(plane.boundsMin, {-2, 0, -1});
    expectVecNear(plane.boundsMax, {2, 0, 1});
    checkTangentsRegenerate(plane, 0.9999f);
}

TEST(Primitives, QuadFollowsGltfTangentConvention) {
    const MeshData quad = makeQuad(2.0f, 1.0f);
    EXPECT_EQ(quad.vertices.size(), 4u);
    EXPECT_EQ(quad.indices.size(), 6u);
    checkMesh(quad);
    expectVecNear(quad.boundsMin, {-1, -0.5f, 0});
    expectVecNear(quad.boundsMax, {1, 0.5f, 0});
    for (const Vertex& v : quad.vertices) {
        expectVecNear(v.normal, {0, 0, 1});
        // Top-left UV origin: u grows with +X, v grows with -Y.
        EXPECT_NEAR(v.uv.x, v.position.x / 2.0f + 0.5f, 1e-6f);
        EXPECT_NEAR(v.uv.y, 0.5f - v.position.y, 1e-6f);
        // The bitangent points to image up, +Y.
        expectVecNear(glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w, {0, 1, 0});
    }
    checkTangentsRegenerate(quad, 0.9999f);
}

TEST(Primitives, GenerateTangentsDetectsMirroredUvs) {
    MeshData quad = makeQuad(1.0f, 1.0f);
    for (Vertex& v : quad.vertices) v.uv.x = 1.0f - v.uv.x;
    generateTangents(quad);
    for (const Vertex& v : quad.vertices) {
        expectVecNear(glm::vec3(v.tangent), {-1, 0, 0});
        EXPECT_EQ(v.tangent.w, -1.0f);
        expectVecNear(glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w, {0, 1, 0});
    }
}

TEST(Primitives, HeightmapLinearMatchesAnalyticNormals) {
    const float sizeX = 8.0f, sizeZ = 6.0f;
    auto h = [&](float u, float v) {
        const float x = (u - 0.5f) * sizeX, z = (v - 0.5f) * sizeZ;
        return 0.1f * x + 0.05f * z;
    };
    const MeshData grid = makeHeightmapGrid(16, 12, sizeX, sizeZ, h);
    EXPECT_EQ(grid.vertices.size(), 17u * 13u);
    EXPECT_EQ(grid.indices.size(), 16u * 12u * 6u);
    checkMesh(grid);
    const glm::vec3 analytic = glm::normalize(glm::vec3(-0.1f, 1.0f, -0.05f));
    for (const Vertex& v : grid.vertices) {
        expectVecNear(v.normal, analytic, 1e-3f);
        EXPECT_NEAR(v.position.y, 0.1f * v.position.x + 0.05f * v.position.z, 1e-5f);
    }
    expectVecNear(grid.boundsMin, {-4, -0.55f, -3}, 1e-5f);
    expectVecNear(grid.boundsMax, {4, 0.55f, 3}, 1e-5f);
    checkTangentsRegenerate(grid, 0.9999f);
}

TEST(Primitives, HeightmapQuadraticInteriorNormals) {
    const float size = 4.0f;
    auto h = [&](float u, float) {
        const float x = (u - 0.5f) * size;
        return 0.05f * x * x;
    };
    const MeshData grid = makeHeightmapGrid(40, 4, size, size, h);
    checkMesh(grid);
    for (const Vertex& v : grid.vertices) {
        if (std::abs(std::abs(v.position.x) - 0.5f * size) < 1e-4f) continue; // one-sided border
        expectVecNear(v.normal, glm::normalize(glm::vec3(-0.1f * v.position.x, 1.0f, 0.0f)), 1e-3f);
    }
}

TEST(Primitives, HeightmapFromImage) {
    // A ramp along +X: 0, 51, 102, 153 (rows identical).
    const uint8_t gray[] = {0, 51, 102, 153, 0, 51, 102, 153, 0, 51, 102, 153};
    const float heightScale = 2.0f;
    const MeshData grid = makeHeightmapFromImage(gray, 4, 3, 3.0f, 2.0f, heightScale);
    EXPECT_EQ(grid.vertices.size(), 12u);
    EXPECT_EQ(grid.indices.size(), 3u * 2u * 6u);
    checkMesh(grid);
    for (size_t i = 0; i < 12; ++i)
        EXPECT_NEAR(grid.vertices[i].position.y, float(gray[i]) / 255.0f * heightScale, 1e-6f);
    const float slope = (51.0f / 255.0f * heightScale) / 1.0f; // dx = 3 / 3
    for (const Vertex& v : grid.vertices)
        expectVecNear(v.normal, glm::normalize(glm::vec3(-slope, 1, 0)), 1e-5f);
    expectVecNear(grid.boundsMin, {-1.5f, 0, -1});
    expectVecNear(grid.boundsMax, {1.5f, 153.0f / 255.0f * heightScale, 1});

    EXPECT_TRUE(makeHeightmapFromImage(gray, 1, 12, 1, 1, 1).vertices.empty());
    EXPECT_TRUE(makeHeightmapFromImage(nullptr, 4, 3, 1, 1, 1).vertices.empty());
}

TEST(Primitives, GenerateNormalsIsAreaWeighted) {
    // Vertex 0 is shared by a big triangle facing +Z and a small one facing +X.
    MeshData mesh;
    const glm::vec3 ps[] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, -1}, {0, 1, 0}};
    for (const glm::vec3& p : ps) mesh.vertices.push_back(Vertex{.position = p});
    mesh.indices = {0, 1, 2, 0, 3, 4};
    generateNormals(mesh);
    // Areas 2 and 0.5: weights 4:1 on the doubled-area cross products.
    expectVecNear(mesh.vertices[0].normal, glm::normalize(glm::vec3(1, 0, 4)));
    expectVecNear(mesh.vertices[1].normal, {0, 0, 1});
    expectVecNear(mesh.vertices[3].normal, {1, 0, 0});
}

TEST(MeshData, ComputeBounds) {
    MeshData mesh;
    mesh.computeBounds();
    expectVecNear(mesh.boundsMin, glm::vec3(0.0f));
    expectVecNear(mesh.boundsMax, glm::vec3(0.0f));
    for (const glm::vec3& p : {glm::vec3(1, -2, 3), glm::vec3(-4, 5, 0), glm::vec3(2, 2, -6)})
        mesh.vertices.push_back(Vertex{.position = p});
    mesh.computeBounds();
    expectVecNear(mesh.boundsMin, {-4, -2, -6});
    expectVecNear(mesh.boundsMax, {2, 5, 3});
}

} // namespace
} // namespace penumbra
