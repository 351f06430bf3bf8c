// SPDX-License-Identifier: MIT
#include "reference/Bvh.h"

#include "penumbra/hierarchy/Primitives.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

namespace penumbra {
namespace {

std::vector<BvhTriangle> randomTriangles(std::mt19937& rng, size_t count) {
    std::uniform_real_distribution<float> centre(-10.0f, 10.0f), edge(-1.5f, 1.5f);
    std::vector<BvhTriangle> tris(count);
    for (BvhTriangle& t : tris) {
        const glm::vec3 c(centre(rng), centre(rng), centre(rng));
        t.p0 = c + glm::vec3(edge(rng), edge(rng), edge(rng));
        t.p1 = c + glm::vec3(edge(rng), edge(rng), edge(rng));
        t.p2 = c + glm::vec3(edge(rng), edge(rng), edge(rng));
    }
    return tris;
}

std::optional<BvhHit> bruteClosest(const std::vector<BvhTriangle>& tris, const ReferenceRay& ray, float tMin, float tMax) {
    std::optional<BvhHit> best;
    for (uint32_t i = 0; i < tris.size(); ++i) {
        std::optional<BvhHit> hit = intersectTriangle(ray, tris[i], tMin, tMax);
        if (!hit) continue;
        hit->triangle = i;
        if (!best || hit->t < best->t) best = hit; // ascending index: ties keep the lowest
    }
    return best;
}

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (;;) {
        const glm::vec3 v(n(rng), n(rng), n(rng));
        if (glm::length(v) > 1e-3f) return glm::normalize(v);
    }
}

TEST(BvhTest, ClosestAndAnyHitMatchBruteForce) {
    std::mt19937 rng(1234);
    const std::vector<BvhTriangle> tris = randomTriangles(rng, 3000);
    const Bvh bvh(tris);
    EXPECT_EQ(bvh.triangleCount(), tris.size());
    EXPECT_LE(bvh.depth(), 80u);

    std::uniform_real_distribution<float> origin(-15.0f, 15.0f), unit(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, tris.size() - 1);
    int hits = 0;
    for (int i = 0; i < 10000; ++i) {
        ReferenceRay ray;
        ray.origin = glm::vec3(origin(rng), origin(rng), origin(rng));
        if (i % 2 == 0) {
            ray.direction = randomUnit(rng);
        } else { // aimed at a point inside a random triangle, so most of these hit something
            const BvhTriangle& t = tris[pick(rng)];
            const float a = unit(rng), b = unit(rng) * (1.0f - a);
            ray.direction = glm::normalize(t.p0 + a * (t.p1 - t.p0) + b * (t.p2 - t.p0) - ray.origin);
        }
        const float tMax = i % 5 == 0 ? 12.0f : 1e30f;
        const std::optional<BvhHit> expected = bruteClosest(tris, ray, 0.0f, tMax);
        const std::optional<BvhHit> actual = bvh.closestHit(ray, 0.0f, tMax);
        ASSERT_EQ(actual.has_value(), expected.has_value()) << "ray " << i;
        EXPECT_EQ(bvh.anyHit(ray, 0.0f, tMax), expected.has_value()) << "ray " << i;
        if (!expected) continue;
        ++hits;
        EXPECT_EQ(actual->triangle, expected->triangle) << "ray " << i;
        EXPECT_EQ(actual->t, expected->t) << "ray " << i;
        EXPECT_EQ(actual->u, expected->u) << "ray " << i;
        EXPECT_EQ(actual->v, expected->v) << "ray " << i;
    }
    EXPECT_GT(hits, 5000);
}

TEST(BvhTest, TriangleIntersectionBarycentricsAndLimits) {
    const BvhTriangle tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::optional<BvhHit> hit = intersectTriangle({{0.25f, 0.5f, 2.0f}, {0, 0, -1}}, tri, 0.0f, 10.0f);
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 2.0f);
    EXPECT_FLOAT_EQ(hit->u, 0.25f);
    EXPECT_FLOAT_EQ(hit->v, 0.5f);
    // Back side hits too (no culling); direction length scales t.
    hit = intersectTriangle({{0.25f, 0.25f, -1.0f}, {0, 0, 2}}, tri, 0.0f, 10.0f);
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 0.5f);
    EXPECT_FALSE(intersectTriangle({{0.25f, 0.5f, 2.0f}, {0, 0, -1}}, tri, 0.0f, 2.0f)); // t < tMax is open
    EXPECT_FALSE(intersectTriangle({{0.25f, 0.5f, 2.0f}, {0, 0, 1}}, tri, 0.0f, 10.0f)); // behind
    EXPECT_FALSE(intersectTriangle({{0.6f, 0.6f, 2.0f}, {0, 0, -1}}, tri, 0.0f, 10.0f)); // outside
    EXPECT_FALSE(intersectTriangle({{0.2f, 0.2f, 0.0f}, {1, 0, 0}}, tri, -1.0f, 10.0f)); // in-plane
    const BvhTriangle degenerate{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
    EXPECT_FALSE(intersectTriangle({{1, 1, 1}, {0, 0, -1}}, degenerate, 0.0f, 10.0f));
    EXPECT_TRUE(intersectTriangle({{1, 0, 1}, {0, 0, -1}}, tri, 0.0f, 10.0f)); // vertex counts
}

TEST(BvhTest, SubdividedPlaneIsWatertight) {
    MeshData plane = makePlane(4.0f, 4.0f, 32);
    std::vector<BvhTriangle> tris;
    for (size_t i = 0; i + 2 < plane.indices.size(); i += 3)
        tris.push_back({plane.vertices[plane.indices[i]].position, plane.vertices[plane.indices[i + 1]].position,
                        plane.vertices[plane.indices[i + 2]].position});
    const Bvh bvh(tris);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> inside(-1.99f, 1.99f), above(0.5f, 5.0f);
    std::uniform_int_distribution<int> gridLine(-15, 15);
    int misses = 0;
    for (int i = 0; i < 20000; ++i) {
        // Targets on grid lines and vertices, the cases a non-watertight test drops.
        glm::vec3 target(inside(rng), 0.0f, inside(rng));
        if (i % 3 != 2) target.x = float(gridLine(rng)) * 0.125f;
        if (i % 3 != 1) target.z = float(gridLine(rng)) * 0.125f;
        const glm::vec3 origin(inside(rng) * 3.0f, above(rng), inside(rng) * 3.0f);
        const ReferenceRay ray{origin, glm::normalize(target - origin)};
        if (!bvh.closestHit(ray, 0.0f, 1e30f)) ++misses;
    }
    EXPECT_EQ(misses, 0);
}

TEST(BvhTest, CoincidentTrianglesAndEmptyTree) {
    const BvhTriangle tri{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    const Bvh bvh(std::vector<BvhTriangle>(500, tri)); // no split possible by centroid
    const std::optional<BvhHit> hit = bvh.closestHit({{0, 0, 1}, {0, 0, -1}}, 0.0f, 10.0f);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->triangle, 0u); // equal distances resolve to the lowest index
    EXPECT_FLOAT_EQ(hit->t, 1.0f);
    EXPECT_LE(bvh.depth(), 80u);

    const Bvh empty;
    EXPECT_FALSE(empty.closestHit({{0, 0, 1}, {0, 0, -1}}, 0.0f, 10.0f));
    EXPECT_FALSE(empty.anyHit({{0, 0, 1}, {0, 0, -1}}, 0.0f, 10.0f));
    EXPECT_EQ(Bvh(std::vector<BvhTriangle>{}).nodeCount(), 0u);
}

TEST(BvhTest, BuildIsDeterministic) {
    std::mt19937 rng(99);
    const std::vector<BvhTriangle> tris = randomTriangles(rng, 2000);
    const Bvh a(tris), b(tris);
    EXPECT_EQ(a.nodeCount(), b.nodeCount());
    EXPECT_EQ(a.depth(), b.depth());
    for (int i = 0; i < 500; ++i) {
        const ReferenceRay ray{glm::vec3(0.0f, 0.0f, -20.0f), randomUnit(rng) + glm::vec3(0.0f, 0.0f, 1.5f)};
        const std::optional<BvhHit> ha = a.closestHit(ray, 0.0f, 1e30f), hb = b.closestHit(ray, 0.0f, 1e30f);
        ASSERT_EQ(ha.has_value(), hb.has_value());
        if (ha) {
            EXPECT_EQ(ha->triangle, hb->triangle);
        }
    }
}

} // namespace
} // namespace penumbra
