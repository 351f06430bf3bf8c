// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace penumbra {

// Points origin + t * direction; direction need not be unit length (t is in units of it).
struct ReferenceRay {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
};

struct BvhTriangle {
    glm::vec3 p0{0.0f};
    glm::vec3 p1{0.0f};
    glm::vec3 p2{0.0f};
};

// Hit point = (1 - u - v) * p0 + u * p1 + v * p2.
struct BvhHit {
    float t = 0.0f;
    float u = 0.0f;
    float v = 0.0f;
    uint32_t triangle = 0; // index in the order the triangles were given
};

// Moller-Trumbore in double precision with inclusive edges, so rays through a shared edge or
// vertex hit at least one of its triangles. Reports hits with tMin < t < tMax; parallel and
// degenerate triangles never hit. `triangle` is left 0.
std::optional<BvhHit> intersectTriangle(const ReferenceRay& ray, const BvhTriangle& tri, float tMin, float tMax);

// Bounding volume hierarchy over triangles, built with a binned surface area heuristic. The
// build is single-threaded and deterministic; queries are const and safe to run concurrently.
class Bvh {
public:
    Bvh() = default;
    explicit Bvh(std::vector<BvhTriangle> triangles);

    // Nearest hit with tMin < t < tMax. Equal distances resolve to the lowest triangle index, so
    // the answer does not depend on the tree's shape.
    std::optional<BvhHit> closestHit(const ReferenceRay& ray, float tMin, float tMax) const;
    // Whether any triangle is hit with tMin < t < tMax (shadow rays).
    bool anyHit(const ReferenceRay& ray, float tMin, float tMax) const;

    size_t triangleCount() const { return mTriangles.size(); }
    size_t nodeCount() const { return mNodes.size(); }
    uint32_t depth() const { return mDepth; }

private:
    // Interior: count == 0, left child at index + 1, right child at `offset`.
    // Leaf: triangles mTriangles[offset .. offset + count).
    struct Node {
        glm::vec3 lo{0.0f};
        uint32_t offset = 0;
        glm::vec3 hi{0.0f};
        uint32_t count = 0;
    };
    struct BuildItem;

    uint32_t build(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, uint32_t depth);
    template <bool kAnyHit>
    std::optional<BvhHit> traverse(const ReferenceRay& ray, float tMin, float tMax) const;

    std::vector<Node> mNodes;
    std::vector<BvhTriangle> mTriangles; // in leaf order
    std::vector<uint32_t> mOriginalIndex; // leaf order -> input order
    uint32_t mDepth = 0;
};

} // namespace penumbra
