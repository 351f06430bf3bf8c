// SPDX-License-Identifier: MIT
#pragma once
// Ray geometry shared by the reference renderers: camera rays from a view-projection, and the
// analytic shapes (spheres, the infinite planes y = h) they intersect beside the triangle BVHs.
#include "reference/Bvh.h"
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <optional>
#include <utility>

namespace penumbra {

inline glm::dvec3 unproject(const glm::dmat4& invViewProj, double x, double y, double z) {
    const glm::dvec4 p = invViewProj * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
}

// The ray through normalised device coordinates (ndcX, ndcY) from the near plane, with the
// distance to the far plane (camera rays end there, as rasterization does).
struct CameraRay {
    ReferenceRay ray;
    double farDistance = 0.0;
};
inline CameraRay cameraRay(const glm::dmat4& invViewProj, double ndcX, double ndcY) {
    const glm::dvec3 nearPoint = unproject(invViewProj, ndcX, ndcY, 0.0);
    const glm::dvec3 farPoint = unproject(invViewProj, ndcX, ndcY, 1.0);
    const double span = glm::length(farPoint - nearPoint);
    return {{glm::vec3(nearPoint), glm::vec3((farPoint - nearPoint) / span)}, span};
}

// Nearest root of |o + t d - c| = r with tMin < t < tMax (numerically stable quadratic).
inline std::optional<double> intersectSphere(const ReferenceRay& ray, const ReferenceSphere& s, double tMin, double tMax) {
    const glm::dvec3 d(ray.direction);
    const glm::dvec3 oc = glm::dvec3(ray.origin) - glm::dvec3(s.centre);
    const double a = glm::dot(d, d);
    const double b = glm::dot(oc, d);
    const double c = glm::dot(oc, oc) - double(s.radius) * double(s.radius);
    const double disc = b * b - a * c;
    if (!(a > 0.0) || disc < 0.0) return std::nullopt;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tMin && t0 < tMax) return t0;
    if (t1 > tMin && t1 < tMax) return t1;
    return std::nullopt;
}

inline std::optional<double> intersectPlane(const ReferenceRay& ray, const ReferencePlane& p, double tMin, double tMax) {
    if (ray.direction.y == 0.0f) return std::nullopt;
    const double t = (double(p.height) - double(ray.origin.y)) / double(ray.direction.y);
    if (t > tMin && t < tMax) return t;
    return std::nullopt;
}

} // namespace penumbra
