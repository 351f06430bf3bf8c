// SPDX-License-Identifier: MIT
#pragma once
// Closed forms the reference renderer is checked against, written independently of it.
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <optional>

namespace penumbra::analytic {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction; // unit
};

inline void setCamera(ReferenceScene& scene, glm::vec3 eye, glm::vec3 target, float fovDeg, float aspect,
                      float nearPlane = 0.1f, float farPlane = 100.0f) {
    scene.view = glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f));
    scene.proj = glm::perspective(glm::radians(fovDeg), aspect, nearPlane, farPlane);
    scene.proj[1][1] *= -1.0f; // Vulkan: row 0 at the top
}

// Through the centre of pixel (x, y): NDC ((x + 0.5) / w * 2 - 1, (y + 0.5) / h * 2 - 1).
inline Ray pixelRay(const ReferenceScene& scene, uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(scene.proj) * glm::dmat4(scene.view));
    const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = (y + 0.5) / h * 2.0 - 1.0;
    const glm::dvec4 a = inv * glm::dvec4(nx, ny, 0.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
    const glm::dvec3 pa = glm::dvec3(a) / a.w, pb = glm::dvec3(b) / b.w;
    return {pa, glm::normalize(pb - pa)};
}

inline glm::dvec3 cameraPosition(const ReferenceScene& scene) {
    return glm::dvec3(glm::inverse(glm::dmat4(scene.view))[3]);
}

inline std::optional<double> sphereHit(const Ray& r, glm::dvec3 centre, double radius) {
    const glm::dvec3 oc = r.origin - centre;
    const double b = glm::dot(oc, r.direction), c = glm::dot(oc, oc) - radius * radius;
    const double disc = b * b - c;
    if (disc < 0.0) return std::nullopt;
    const double t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
    if (t0 > 0.0) return t0;
    if (t1 > 0.0) return t1;
    return std::nullopt;
}

inline std::optional<double> groundHit(const Ray& r, double height) {
    if (r.direction.y == 0.0) return std::nullopt;
    const double t = (height - r.origin.y) / r.direction.y;
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

// Slab test against the box -half..half in the local space of `world` (rigid); the outward
// world normal of the entry face goes to *normal, its index (0..5) to *face.
inline std::optional<double> boxHit(const Ray& r, const glm::dmat4& world, glm::dvec3 half, glm::dvec3* normal,
                                    int* face) {
    const glm::dmat4 inv = glm::inverse(world);
    const glm::dvec3 o = glm::dvec3(inv * glm::dvec4(r.origin, 1.0)), d = glm::dvec3(inv * glm::dvec4(r.direction, 0.0));
    double tNear = -1e300, tFar = 1e300;
    int axis = -1;
    double sign = 0.0;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (std::abs(o[a]) > half[a]) return std::nullopt;
            continue;
        }
        double t0 = (-half[a] - o[a]) / d[a], t1 = (half[a] - o[a]) / d[a];
        const double s = d[a] > 0.0 ? -1.0 : 1.0;
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) {
            tNear = t0;
            axis = a;
            sign = s;
        }
        tFar = std::min(tFar, t1);
    }
    if (tNear > tFar || tNear <= 0.0 || axis < 0) return std::nullopt;
    glm::dvec3 local(0.0);
    local[axis] = sign;
    if (normal) *normal = glm::normalize(glm::dmat3(world) * local);
    if (face) *face = axis * 2 + (sign > 0.0 ? 0 : 1);
    return tNear;
}

// ambient * albedo + shadow * sun * (albedo * N.L + (N.L > 0 ? ks * (N.H)^shininess : 0)) + albedo * emissive
inline glm::dvec3 blinnPhong(glm::dvec3 n, glm::dvec3 l, glm::dvec3 v, const ReferenceMaterial& m, glm::dvec3 sun,
                             glm::dvec3 ambient, double shadow) {
    const glm::dvec3 albedo(m.albedo);
    const double ndl = std::max(glm::dot(n, l), 0.0);
    const glm::dvec3 h = glm::normalize(l + v);
    const double spec = ndl > 0.0 ? m.specular * std::pow(std::max(glm::dot(n, h), 0.0), double(m.shininess)) : 0.0;
    return ambient * albedo + shadow * sun * (albedo * ndl + spec) + albedo * double(m.emissive);
}

} // namespace penumbra::analytic
