// SPDX-License-Identifier: MIT
#include "render/ShadowCascades.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

// The part of segment a..b inside every plane (dot(p.xyz, x) + p.w >= 0) as parameters t0..t1.
bool clip(const glm::dvec4* planes, int count, glm::dvec3 a, glm::dvec3 b, double& t0, double& t1) {
    t0 = 0.0;
    t1 = 1.0;
    for (int i = 0; i < count; ++i) {
        const double da = glm::dot(glm::dvec3(planes[i]), a) + planes[i].w;
        const double db = glm::dot(glm::dvec3(planes[i]), b) + planes[i].w;
        if (da < 0.0 && db < 0.0) return false;
        if (da < 0.0) t0 = std::max(t0, da / (da - db));
        else if (db < 0.0) t1 = std::min(t1, da / (da - db));
    }
    return t0 <= t1;
}

// Nearest and farthest light depth (-z in light view space) of the scene's box (given by its
// corners in light view space) within the column |x - c.x| <= h, |y - c.y| <= h; false if they miss.
bool columnDepths(const std::array<glm::dvec3, 8>& corners, const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                  const glm::dmat4& lightView, glm::dvec2 c, double h, double& nearest, double& farthest) {
    const glm::dvec4 column[4] = {{1, 0, 0, h - c.x}, {-1, 0, 0, h + c.x}, {0, 1, 0, h - c.y}, {0, -1, 0, h + c.y}};
    nearest = 1e300;
    farthest = -1e300;
    auto add = [&](glm::dvec3 p) {
        nearest = std::min(nearest, -p.z);
        farthest = std::max(farthest, -p.z);
    };
    double t0, t1;
    // The box's edges inside the column.
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit) && clip(column, 4, corners[i], corners[i | bit], t0, t1)) {
                const glm::dvec3 d = corners[i | bit] - corners[i];
                add(corners[i] + d * t0);
                add(corners[i] + d * t1);
            }
    // The column's four edges (lines along the light) inside the box, in world space.
    const glm::dmat4 toWorld = glm::inverse(lightView);
    const glm::dvec4 box[6] = {{1, 0, 0, -boxMin.x}, {-1, 0, 0, boxMax.x}, {0, 1, 0, -boxMin.y},
                               {0, -1, 0, boxMax.y}, {0, 0, 1, -boxMin.z}, {0, 0, -1, boxMax.z}};
    double zLo = 1e300, zHi = -1e300;
    for (const glm::dvec3& p : corners) {
        zLo = std::min(zLo, p.z);
        zHi = std::max(zHi, p.z);
    }
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 xy = c + h * glm::dvec2((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0);
        const glm::dvec3 a(toWorld * glm::dvec4(xy, zLo - 1.0, 1.0)), b(toWorld * glm::dvec4(xy, zHi + 1.0, 1.0));
        if (clip(box, 6, a, b, t0, t1)) {
            add(glm::dvec3(lightView * glm::dvec4(a + (b - a) * t0, 1.0)));
            add(glm::dvec3(lightView * glm::dvec4(a + (b - a) * t1, 1.0)));
        }
    }
    return nearest <= farthest;
}

} // namespace

std::array<float, kMaxCascades + 1> cascadeSplits(float nearPlane, float farPlane, int count, float lambda) {
    const int n = std::clamp(count, 1, kMaxCascades);
    const double lo = std::max(double(nearPlane), 1e-6), hi = std::max(double(farPlane), lo * 1.0001);
    const double l = std::clamp(double(lambda), 0.0, 1.0);
    std::array<float, kMaxCascades + 1> out{};
    for (int i = 0; i <= kMaxCascades; ++i) {
        const double f = double(std::min(i, n)) / double(n);
        out[size_t(i)] = float(l * lo * std::pow(hi / lo, f) + (1.0 - l) * (lo + (hi - lo) * f));
    }
    out[0] = float(lo);
    out[size_t(n)] = float(hi);
    return out;
}

glm::vec3 cascadeTile(int index, int count) {
    if (count <= 1) return {0.0f, 0.0f, 1.0f};
    return {0.5f * float(index & 1), 0.5f * float((index >> 1) & 1), 0.5f};
}

uint32_t cascadeAtlasSize(uint32_t resolution, int count) { return count > 1 ? 2 * resolution : resolution; }

CascadeSet fitCascades(const ShadowPass::LightFit& base, const SceneView& view, const ShadowSettings& s,
                       uint32_t resolution, float marginTexels) {
    CascadeSet set;
    set.count = std::clamp(s.cascades, 1, kMaxCascades);
    const glm::dmat4 invView = glm::inverse(glm::dmat4(view.view));
    const glm::dvec3 eye = glm::dvec3(view.cameraPosition) + glm::dvec3(view.cascadeFitShift);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(invView * glm::dvec4(0, 0, -1, 0)));
    const double tanX = 1.0 / std::abs(double(view.proj[0][0])), tanY = 1.0 / std::abs(double(view.proj[1][1]));
    const double k2 = tanX * tanX + tanY * tanY;
    const float nearPlane = std::max(view.nearPlane, 1e-4f);
    float farDepth = s.cascadeDistance;
    if (farDepth <= 0.0f) {
        double deepest = 0.0;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 c{(i & 1) ? view.boundsMax.x : view.boundsMin.x, (i & 2) ? view.boundsMax.y : view.boundsMin.y,
                               (i & 4) ? view.boundsMax.z : view.boundsMin.z};
            deepest = std::max(deepest, glm::dot(c - eye, forward));
        }
        // Rounded up to 2^(k/4): the splits, and with them the cascades' sizes, hold still.
        farDepth = deepest > 0.0 ? float(std::exp2(std::ceil(std::log2(deepest) * 4.0) / 4.0)) : view.farPlane;
    }
    farDepth = std::clamp(farDepth, nearPlane * 1.01f, std::max(view.farPlane, nearPlane * 1.01f));
    set.splits = cascadeSplits(nearPlane, farDepth, set.count, s.cascadeLambda);

    const glm::dmat4 lightView(base.view);
    const glm::dvec3 boxMin(view.boundsMin), boxMax(view.boundsMax);
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 8; ++i)
        corners[size_t(i)] = glm::dvec3(lightView * glm::dvec4((i & 1) ? boxMax.x : boxMin.x, (i & 2) ? boxMax.y : boxMin.y,
                                                               (i & 4) ? boxMax.z : boxMin.z, 1.0));
    const glm::dvec2 baseMid = 0.5 * (glm::dvec2(base.lo) + glm::dvec2(base.hi));
    const glm::dvec2 baseHalf = 0.5 * (glm::dvec2(base.hi) - glm::dvec2(base.lo));
    const double baseNear = base.nearPlane, baseFar = base.farPlane;
    const double res = double(resolution);
    const double margin = std::clamp(double(marginTexels), 0.0, 0.25 * res);
    const double blend = std::clamp(double(s.cascadeBlend), 0.0, 0.5);
    for (int i = 0; i < set.count; ++i) {
        ShadowCascade& c = set.cascades[size_t(i)];
        const double end = set.splits[size_t(i) + 1];
        double start = set.splits[size_t(i)];
        if (i > 0) start = std::max(double(nearPlane), start - blend * (start - set.splits[size_t(i) - 1]));
        c.sliceNear = float(start);
        c.sliceFar = float(end);
        // The smallest sphere around the slice's two rectangles (centred on the view axis).
        const double r0 = start * start * k2, r1 = end * end * k2; // squared rim radii
        double z = 0.5 * (end * end - start * start + r1 - r0) / (end - start);
        z = std::clamp(z, start, end);
        c.radius = std::sqrt(std::max((z - start) * (z - start) + r0, (end - z) * (end - z) + r1));
        c.centre = eye + forward * z;
        c.halfWidth = c.radius * res / (res - 2.0 * margin);
        c.texelWorld = 2.0 * c.halfWidth / res;
        glm::dvec2 mid(lightView * glm::dvec4(c.centre, 1.0));
        if (s.cascadeSnap) mid = glm::floor(mid / c.texelWorld + 0.5) * c.texelWorld;
        double nearest = baseNear, farthest = baseFar;
        if (columnDepths(corners, boxMin, boxMax, lightView, mid, c.halfWidth, nearest, farthest)) {
            const double centreDepth = -(lightView * glm::dvec4(c.centre, 1.0)).z;
            farthest = std::min(farthest, centreDepth + c.halfWidth);
            const double slack = 1e-3 * (farthest - nearest) + 2.0 * c.texelWorld;
            nearest -= slack;
            farthest = std::max(farthest, nearest) + slack;
        } else {
            nearest = baseNear;
            farthest = baseFar;
        }
        if (s.cascadeSnap) {
            const double step = std::exp2(std::ceil(std::log2(std::max(farthest - nearest, 1e-6)))) / 4.0;
            nearest = std::floor(nearest / step) * step;
            farthest = nearest + 8.0 * step;
        }
        c.depthRange = farthest - nearest;
        c.viewProj = glm::ortho(mid.x - c.halfWidth, mid.x + c.halfWidth, mid.y - c.halfWidth, mid.y + c.halfWidth,
                                nearest, farthest) *
                     lightView;
        const glm::vec3 tile = cascadeTile(i, set.count);
        // Cascade NDC = (base NDC * baseHalf + baseMid - mid) / halfWidth; uv = (NDC / 2 + 1/2) * side + corner.
        const glm::dvec2 scale = 0.5 * double(tile.z) * baseHalf / c.halfWidth;
        const glm::dvec2 offset = (0.5 * (baseMid - mid) / c.halfWidth + 0.5) * double(tile.z) + glm::dvec2(tile.x, tile.y);
        c.uv = glm::vec4(float(scale.x), float(scale.y), float(offset.x), float(offset.y));
        c.depth = glm::vec2(float((baseFar - baseNear) / c.depthRange), float((baseNear - nearest) / c.depthRange));
    }
    return set;
}

} // namespace penumbra
