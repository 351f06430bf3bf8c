// SPDX-License-Identifier: MIT
#include "reference/Bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace penumbra {
namespace {

constexpr uint32_t kBins = 16;
constexpr uint32_t kMinLeafSize = 2;  // never split below this
constexpr uint32_t kMaxLeafSize = 8;  // always split above this
constexpr float kTraversalCost = 1.0f; // relative to one triangle test
// SAH splits may be lopsided; below this depth they give way to balanced median splits, which
// bounds the depth by kMaxSahDepth + log2(triangles) and so the traversal stack.
constexpr uint32_t kMaxSahDepth = 48;
constexpr size_t kStackSize = 128;
// Slab exit distances grow by 2 * gamma(3) (Pharr et al., PBR 3rd ed. 3.9.2) so rounding never
// culls a box the ray touches.
constexpr float kGamma3 = 3.0f * 0.5f * std::numeric_limits<float>::epsilon() /
                          (1.0f - 3.0f * 0.5f * std::numeric_limits<float>::epsilon());
constexpr float kRobustExit = 1.0f + 2.0f * kGamma3;
// Direction components below this are replaced by it (keeping the sign): the slab test then
// never multiplies 0 by infinity.
constexpr float kMinDirection = 1e-30f;

struct Bounds {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};

    void grow(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Bounds& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    // Half the surface area; the SAH only needs ratios.
    float halfArea() const {
        const glm::vec3 e = glm::max(hi - lo, glm::vec3(0.0f));
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

struct StackEntry {
    uint32_t node;
    float tEntry;
};

} // namespace

struct Bvh::BuildItem {
    Bounds bounds;
    glm::vec3 centroid;
    uint32_t index;
};

std::optional<BvhHit> intersectTriangle(const ReferenceRay& ray, const BvhTriangle& tri, float tMin, float tMax) {
    const glm::dvec3 d(ray.direction);
    const glm::dvec3 p0(tri.p0);
    const glm::dvec3 e1 = glm::dvec3(tri.p1) - p0;
    const glm::dvec3 e2 = glm::dvec3(tri.p2) - p0;
    const glm::dvec3 pvec = glm::cross(d, e2);
    const double det = glm::dot(e1, pvec);
    if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
    const double invDet = 1.0 / det;
    const glm::dvec3 tvec = glm::dvec3(ray.origin) - p0;
    const double u = glm::dot(tvec, pvec) * invDet;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 qvec = glm::cross(tvec, e1);
    const double v = glm::dot(d, qvec) * invDet;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    const double t = glm::dot(e2, qvec) * invDet;
    if (!(t > double(tMin) && t < double(tMax))) return std::nullopt;
    return BvhHit{float(t), float(u), float(v), 0};
}

Bvh::Bvh(std::vector<BvhTriangle> triangles) {
    if (triangles.empty()) return;
    std::vector<BuildItem> items(triangles.size());
    for (size_t i = 0; i < triangles.size(); ++i) {
        const BvhTriangle& t = triangles[i];
        items[i].bounds.grow(t.p0);
        items[i].bounds.grow(t.p1);
        items[i].bounds.grow(t.p2);
        items[i].centroid = (t.p0 + t.p1 + t.p2) / 3.0f;
        items[i].index = uint32_t(i);
    }
    mNodes.reserve(2 * triangles.size());
    build(items, 0, uint32_t(items.size()), 1);
    mTriangles.reserve(items.size());
    mOriginalIndex.reserve(items.size());
    for (const BuildItem& item : items) {
        mTriangles.push_back(triangles[item.index]);
        mOriginalIndex.push_back(item.index);
    }
}

uint32_t Bvh::build(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, uint32_t depth) {
    const uint32_t nodeIndex = uint32_t(mNodes.size());
    mNodes.emplace_back();
    mDepth = std::max(mDepth, depth);
    Bounds bounds, centroids;
    for (uint32_t i = begin; i < end; ++i) {
        bounds.grow(items[i].bounds);
        centroids.grow(items[i].centroid);
    }
    mNodes[nodeIndex].lo = bounds.lo;
    mNodes[nodeIndex].hi = bounds.hi;
    const uint32_t count = end - begin;
    auto makeLeaf = [&] {
        mNodes[nodeIndex].offset = begin;
        mNodes[nodeIndex].count = count;
        return nodeIndex;
    };
    if (count <= kMinLeafSize) return makeLeaf();

    const glm::vec3 extent = centroids.hi - centroids.lo;
    int widest = 0;
    for (int a = 1; a < 3; ++a)
        if (extent[a] > extent[widest]) widest = a;
    if (!(extent[widest] > 0.0f) && count <= kMaxLeafSize) return makeLeaf();

    uint32_t mid = begin;
    if (extent[widest] > 0.0f && depth < kMaxSahDepth) {
        float bestCost = std::numeric_limits<float>::infinity();
        int bestAxis = -1;
        uint32_t bestSplit = 0;
        auto binOf = [&](const BuildItem& item, int axis) {
            const float scale = float(kBins) / extent[axis];
            const auto b = uint32_t((item.centroid[axis] - centroids.lo[axis]) * scale);
            return std::min(b, kBins - 1);
        };
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0f)) continue;
            std::array<Bounds, kBins> binBounds{};
            std::array<uint32_t, kBins> binCount{};
            for (uint32_t i = begin; i < end; ++i) {
                const uint32_t b = binOf(items[i], axis);
                binBounds[b].grow(items[i].bounds);
                ++binCount[b];
            }
            // rightArea[s], rightCount[s]: bins s .. kBins-1.
            std::array<float, kBins> rightArea{};
            std::array<uint32_t, kBins> rightCount{};
            Bounds acc;
            uint32_t n = 0;
            for (uint32_t s = kBins - 1; s > 0; --s) {
                acc.grow(binBounds[s]);
                n += binCount[s];
                rightArea[s] = acc.halfArea();
                rightCount[s] = n;
            }
            acc = Bounds{};
            n = 0;
            for (uint32_t s = 1; s < kBins; ++s) {
                acc.grow(binBounds[s - 1]);
                n += binCount[s - 1];
                if (n == 0 || rightCount[s] == 0) continue;
                const float cost = acc.halfArea() * float(n) + rightArea[s] * float(rightCount[s]);
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = axis;
                    bestSplit = s;
                }
            }
        }
        const float parentArea = bounds.halfArea();
        const float splitCost = parentArea > 0.0f ? kTraversalCost + bestCost / parentArea : bestCost;
        if (bestAxis >= 0 && splitCost >= float(count) && count <= kMaxLeafSize) return makeLeaf();
        if (bestAxis >= 0) {
            auto first = items.begin() + begin, last = items.begin() + end;
            mid = uint32_t(std::partition(first, last, [&](const BuildItem& item) {
                               return binOf(item, bestAxis) < bestSplit;
                           }) - items.begin());
        }
    }
    if (mid == begin || mid == end) {
        // Balanced split on the widest axis; ties broken by input index so every standard
        // library gives the same tree.
        mid = begin + count / 2;
        std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                         [&](const BuildItem& a, const BuildItem& b) {
                             if (a.centroid[widest] != b.centroid[widest]) return a.centroid[widest] < b.centroid[widest];
                             return a.index < b.index;
                         });
    }
    build(items, begin, mid, depth + 1); // lands at nodeIndex + 1
    const uint32_t right = build(items, mid, end, depth + 1);
    mNodes[nodeIndex].offset = right;
    mNodes[nodeIndex].count = 0;
    return nodeIndex;
}

std::optional<BvhHit> Bvh::closestHit(const ReferenceRay& ray, float tMin, float tMax) const {
    return traverse<false>(ray, tMin, tMax);
}

bool Bvh::anyHit(const ReferenceRay& ray, float tMin, float tMax) const {
    return traverse<true>(ray, tMin, tMax).has_value();
}

template <bool kAnyHit>
std::optional<BvhHit> Bvh::traverse(const ReferenceRay& ray, float tMin, float tMax) const {
    if (mNodes.empty() || !(tMin < tMax)) return std::nullopt;
    glm::vec3 invDir;
    for (int a = 0; a < 3; ++a) {
        float d = ray.direction[a];
        if (std::abs(d) < kMinDirection) d = std::copysign(kMinDirection, d);
        invDir[a] = 1.0f / d;
    }
    std::optional<BvhHit> best;
    // Entry distance of the node's box, or false when the ray misses it (or only reaches it
    // beyond the best hit so far; equal distances still enter, for the index tie-break).
    auto enter = [&](uint32_t node, float& tEntry) {
        const Node& n = mNodes[node];
        const glm::vec3 t0 = (n.lo - ray.origin) * invDir;
        const glm::vec3 t1 = (n.hi - ray.origin) * invDir;
        const glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
        const float limit = best ? best->t : tMax;
        tEntry = std::max(std::max(tNear.x, tNear.y), std::max(tNear.z, tMin));
        const float tExit = std::min(std::min(tFar.x, tFar.y), tFar.z) * kRobustExit;
        return tEntry <= std::min(tExit, limit);
    };

    std::array<StackEntry, kStackSize> stack;
    size_t size = 0;
    float rootEntry = 0.0f;
    if (!enter(0, rootEntry)) return std::nullopt;
    uint32_t node = 0;
    for (;;) {
        const Node& n = mNodes[node];
        bool descended = false;
        if (n.count > 0) {
            for (uint32_t i = n.offset; i < n.offset + n.count; ++i) {
                std::optional<BvhHit> hit = intersectTriangle(ray, mTriangles[i], tMin, tMax);
                if (!hit) continue;
                hit->triangle = mOriginalIndex[i];
                if constexpr (kAnyHit) return hit;
                if (!best || hit->t < best->t || (hit->t == best->t && hit->triangle < best->triangle)) best = hit;
            }
        } else {
            const uint32_t left = node + 1, right = n.offset;
            float tLeft = 0.0f, tRight = 0.0f;
            const bool hitLeft = enter(left, tLeft), hitRight = enter(right, tRight);
            if (hitLeft && hitRight) {
                const bool leftFirst = tLeft <= tRight;
                stack[size++] = leftFirst ? StackEntry{right, tRight} : StackEntry{left, tLeft};
                node = leftFirst ? left : right;
                descended = true;
            } else if (hitLeft || hitRight) {
                node = hitLeft ? left : right;
                descended = true;
            }
        }
        if (descended) continue;
        for (;;) {
            if (size == 0) return best;
            const StackEntry e = stack[--size];
            if (!best || e.tEntry <= best->t) {
                node = e.node;
                break;
            }
        }
    }
}

} // namespace penumbra
