// SPDX-License-Identifier: MIT
#include "render/ShadowReach.h"

#include "render/Frustum.h"
#include "render/ResourceManager.h"

#include <algorithm>
#include <array>

namespace penumbra {
namespace {

using Planes = std::array<glm::dvec4, 6>;

// The part of segment a..b on the inner side of every plane (plane . (p, 1) >= 0), as its two
// ends; false when nothing is left.
bool clipSegment(const Planes& planes, glm::dvec3 a, glm::dvec3 b, glm::dvec3& outA, glm::dvec3& outB) {
    double t0 = 0.0, t1 = 1.0;
    for (const glm::dvec4& p : planes) {
        const double da = glm::dot(glm::dvec3(p), a) + p.w, db = glm::dot(glm::dvec3(p), b) + p.w;
        if (da < 0.0 && db < 0.0) return false;
        if (da < 0.0) t0 = std::max(t0, da / (da - db));
        else if (db < 0.0) t1 = std::min(t1, da / (da - db));
    }
    if (t0 > t1) return false;
    outA = a + (b - a) * t0;
    outB = a + (b - a) * t1;
    return true;
}

// The 12 edges of a box given by its 8 corners, corner i at bits (x, y, z) of i.
template <class F> void forEachEdge(const std::array<glm::dvec3, 8>& c, F&& f) {
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) f(c[i], c[i | bit]);
}

} // namespace

ShadowReach::ShadowReach(const glm::mat4& viewProj, const glm::mat4& lightViewProj, glm::vec3 margin, bool depthTest,
                         const glm::vec3* receiversMin, const glm::vec3* receiversMax)
    : mLight(lightViewProj), mDepthTest(depthTest) {
    const glm::dmat4 light(lightViewProj);
    const glm::dmat4 invView = glm::inverse(glm::dmat4(viewProj));
    const glm::dvec3 m(margin);
    // Where receivers can be, in world space: the receivers' box when given, else the map's box
    // in light-space NDC grown by the margin (receivers that far outside still read texels
    // inside through their lookup offset and filter).
    Planes box;
    std::array<glm::dvec3, 8> boxCorners;
    if (receiversMin && receiversMax) {
        const glm::dvec3 lo(*receiversMin), hi(*receiversMax);
        box = {glm::dvec4(1, 0, 0, -lo.x), glm::dvec4(-1, 0, 0, hi.x), glm::dvec4(0, 1, 0, -lo.y),
               glm::dvec4(0, -1, 0, hi.y), glm::dvec4(0, 0, 1, -lo.z), glm::dvec4(0, 0, -1, hi.z)};
        for (int i = 0; i < 8; ++i) boxCorners[i] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    } else {
        const glm::dmat4 t = glm::transpose(light); // t[k]: row k of the light's matrix
        box = {t[0] + glm::dvec4(0, 0, 0, 1 + m.x), glm::dvec4(0, 0, 0, 1 + m.x) - t[0], t[1] + glm::dvec4(0, 0, 0, 1 + m.y),
               glm::dvec4(0, 0, 0, 1 + m.y) - t[1], t[2] + glm::dvec4(0, 0, 0, m.z),      glm::dvec4(0, 0, 0, 1 + m.z) - t[2]};
        const glm::dmat4 invLight = glm::inverse(light);
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 b{(i & 1) ? 1 + m.x : -1 - m.x, (i & 2) ? 1 + m.y : -1 - m.y, (i & 4) ? 1 + m.z : -m.z};
            boxCorners[i] = glm::dvec3(invLight * glm::dvec4(b, 1.0));
        }
    }
    const Frustum view(viewProj);
    Planes frustum;
    for (int i = 0; i < 6; ++i) frustum[i] = glm::dvec4(view.plane(i));
    std::array<glm::dvec3, 8> frustumCorners;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec4 w = invView * glm::dvec4((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : 0.0, 1.0);
        frustumCorners[i] = glm::dvec3(w) / w.w;
    }
    // R's vertices lie on the edges of the frustum inside the box and the box's inside the frustum.
    glm::dvec3 lo(1e300), hi(-1e300);
    auto add = [&](glm::dvec3 p) {
        const glm::dvec3 q(light * glm::dvec4(p, 1.0));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
        mEmpty = false;
    };
    glm::dvec3 a, b;
    forEachEdge(frustumCorners, [&](glm::dvec3 p, glm::dvec3 q) {
        if (clipSegment(box, p, q, a, b)) {
            add(a);
            add(b);
        }
    });
    forEachEdge(boxCorners, [&](glm::dvec3 p, glm::dvec3 q) {
        if (clipSegment(frustum, p, q, a, b)) {
            add(a);
            add(b);
        }
    });
    // The texels those receivers read lie within the margin of them across the light; a 1e-4
    // NDC slack covers the rounding of the clipping.
    mLo = glm::vec3(lo - m - 1e-4);
    mHi = glm::vec3(hi + m + 1e-4);
    // Nothing draws outside the map's sides (a cascade's tile): R is cut to them, grown by the margin.
    mLo = glm::max(mLo, glm::vec3(-1.0f - margin.x, -1.0f - margin.y, mLo.z));
    mHi = glm::min(mHi, glm::vec3(1.0f + margin.x, 1.0f + margin.y, mHi.z));
    if (mLo.x > mHi.x || mLo.y > mHi.y) mEmpty = true;
}

bool ShadowReach::reaches(glm::vec3 boxMin, glm::vec3 boxMax) const {
    if (mEmpty) return false;
    glm::vec3 lo, hi;
    transformBounds(mLight, boxMin, boxMax, lo, hi);
    if (hi.x < mLo.x || lo.x > mHi.x || hi.y < mLo.y || lo.y > mHi.y) return false;
    return !mDepthTest || lo.z <= mHi.z;
}

CasterSelection selectCasters(const SceneView& view, const ResourceManager& resources, const ShadowReach* reach) {
    CasterSelection out;
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < view.draws.size(); ++i) {
        const DrawItem& d = view.draws[i];
        if (!d.castShadows) continue;
        const GpuMesh* mesh = resources.mesh(d.mesh);
        if (reach && mesh) {
            glm::vec3 lo, hi;
            transformBounds(d.world, mesh->boundsMin, mesh->boundsMax, lo, hi);
            if (!reach->reaches(lo, hi)) {
                out.culled++;
                continue;
            }
        }
        out.casters.push_back(&d);
        h = (h ^ uint64_t(i)) * 1099511628211ull;
    }
    out.setKey = out.culled > 0 ? (h ? h : 1) : 0;
    return out;
}

} // namespace penumbra
