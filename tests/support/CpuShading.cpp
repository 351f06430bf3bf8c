// SPDX-License-Identifier: MIT
#include "support/CpuShading.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra {
namespace {

constexpr float kMinT = 1e-4f;
constexpr float kParallelEpsilon = 1e-12f;

glm::vec3 unproject(const glm::mat4& invViewProj, float x, float y, float z) {
    glm::vec4 p = invViewProj * glm::vec4(x, y, z, 1.0f);
    return glm::vec3(p) / p.w;
}

std::optional<float> nearestPositive(float tNear, float tFar) {
    if (tNear > kMinT) return tNear;
    if (tFar > kMinT) return tFar;
    return std::nullopt;
}

} // namespace

Ray cameraRay(const glm::mat4& invViewProj, uint32_t px, uint32_t py, uint32_t width, uint32_t height) {
    float ndcX = (float(px) + 0.5f) / float(width) * 2.0f - 1.0f;
    float ndcY = (float(py) + 0.5f) / float(height) * 2.0f - 1.0f;
    glm::vec3 nearPoint = unproject(invViewProj, ndcX, ndcY, 0.0f);
    glm::vec3 farPoint = unproject(invViewProj, ndcX, ndcY, 1.0f);
    return Ray{nearPoint, glm::normalize(farPoint - nearPoint)};
}

std::optional<float> intersectSphere(const Ray& ray, glm::vec3 centre, float radius) {
    glm::vec3 oc = ray.origin - centre;
    float a = glm::dot(ray.direction, ray.direction);
    float halfB = glm::dot(oc, ray.direction);
    float c = glm::dot(oc, oc) - radius * radius;
    float discriminant = halfB * halfB - a * c;
    if (a <= 0.0f || discriminant < 0.0f) return std::nullopt;
    float root = std::sqrt(discriminant);
    return nearestPositive((-halfB - root) / a, (-halfB + root) / a);
}

std::optional<float> intersectPlaneY(const Ray& ray, float height) {
    if (std::abs(ray.direction.y) < kParallelEpsilon) return std::nullopt;
    float t = (height - ray.origin.y) / ray.direction.y;
    if (t > kMinT) return t;
    return std::nullopt;
}

std::optional<float> intersectBox(const Ray& ray, const glm::mat4& boxWorld, glm::vec3 halfExtents,
                                  glm::vec3* outNormalWorld) {
    glm::mat4 worldToLocal = glm::inverse(boxWorld);
    // The local direction is deliberately not normalised so local t equals world t.
    glm::vec3 origin = glm::vec3(worldToLocal * glm::vec4(ray.origin, 1.0f));
    glm::vec3 direction = glm::vec3(worldToLocal * glm::vec4(ray.direction, 0.0f));

    float tNear = -std::numeric_limits<float>::infinity();
    float tFar = std::numeric_limits<float>::infinity();
    int nearAxis = -1;
    int farAxis = -1;
    float nearSign = 0.0f;
    float farSign = 0.0f;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(direction[axis]) < kParallelEpsilon) {
            if (std::abs(origin[axis]) > halfExtents[axis]) return std::nullopt;
            continue;
        }
        float t0 = (-halfExtents[axis] - origin[axis]) / direction[axis];
        float t1 = (halfExtents[axis] - origin[axis]) / direction[axis];
        // Entering through the -face when moving in +axis, so that face's normal is -axis.
        float entrySign = direction[axis] > 0.0f ? -1.0f : 1.0f;
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) {
            tNear = t0;
            nearAxis = axis;
            nearSign = entrySign;
        }
        if (t1 < tFar) {
            tFar = t1;
            farAxis = axis;
            farSign = -entrySign;
        }
    }
    if (tNear > tFar) return std::nullopt;
    std::optional<float> t = nearestPositive(tNear, tFar);
    if (!t) return std::nullopt;
    if (outNormalWorld) {
        bool entered = tNear > kMinT;
        int axis = entered ? nearAxis : farAxis;
        glm::vec3 localNormal(0.0f);
        if (axis >= 0) localNormal[axis] = entered ? nearSign : farSign;
        // Normals transform by the inverse transpose of the linear part.
        *outNormalWorld = glm::normalize(glm::transpose(glm::mat3(worldToLocal)) * localNormal);
    }
    return t;
}

glm::vec3 blinnPhong(const BlinnPhongInput& in) {
    glm::vec3 n = glm::normalize(in.normal);
    glm::vec3 l = glm::normalize(in.toLight);
    glm::vec3 v = glm::normalize(in.toViewer);
    glm::vec3 h = glm::normalize(l + v);
    float ndl = std::max(glm::dot(n, l), 0.0f);
    float specular = ndl > 0.0f ? in.specularStrength * std::pow(std::max(glm::dot(n, h), 0.0f), in.shininess) : 0.0f;
    glm::vec3 direct = in.albedo * ndl + glm::vec3(specular);
    return in.ambientColor * in.albedo + in.shadow * in.sunColor * in.sunIntensity * direct;
}

float acesNarkowicz(float x) {
    float mapped = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
    return std::clamp(mapped, 0.0f, 1.0f);
}

glm::vec3 reinhardExtended(glm::vec3 c, float whitePoint) {
    float w2 = whitePoint * whitePoint;
    return c * (glm::vec3(1.0f) + c / w2) / (glm::vec3(1.0f) + c);
}

float linearToSrgb(float linear) {
    if (linear <= 0.0031308f) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float srgb) {
    if (srgb <= 0.04045f) return srgb / 12.92f;
    return std::pow((srgb + 0.055f) / 1.055f, 2.4f);
}

uint8_t toUnorm8(float v) {
    if (!(v > 0.0f)) return 0;
    return uint8_t(std::lround(std::min(v, 1.0f) * 255.0f));
}

glm::vec3 displayedColor(glm::vec3 hdr, float exposureEv) {
    glm::vec3 exposed = hdr * std::exp2(exposureEv);
    glm::vec3 out;
    for (int c = 0; c < 3; ++c) out[c] = linearToSrgb(acesNarkowicz(exposed[c]));
    return out;
}

} // namespace penumbra
