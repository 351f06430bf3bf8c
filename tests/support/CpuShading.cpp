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


glm::vec3 hableFilmic(glm::vec3 c, float whitePoint) {
    auto f = [](double x) {
        const double A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
        return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
    };
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) out[i] = float(std::clamp(f(c[i]) / f(whitePoint), 0.0, 1.0));
    return out;
}

glm::vec3 khronosPbrNeutral(glm::vec3 c) {
    const double startCompression = 0.8 - 0.04, desaturation = 0.15;
    double r = c.r, g = c.g, b = c.b;
    const double x = std::min(r, std::min(g, b));
    const double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    r -= offset;
    g -= offset;
    b -= offset;
    const double peak = std::max(r, std::max(g, b));
    if (peak >= startCompression) {
        const double d = 1.0 - startCompression;
        const double newPeak = 1.0 - d * d / (peak + d - startCompression);
        r *= newPeak / peak;
        g *= newPeak / peak;
        b *= newPeak / peak;
        const double w = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
        r += (newPeak - r) * w;
        g += (newPeak - g) * w;
        b += (newPeak - b) * w;
    }
    return glm::clamp(glm::vec3(float(r), float(g), float(b)), 0.0f, 1.0f);
}

glm::vec3 gradeHsv(glm::vec3 rgb, float hueShiftDeg, float saturation, float value) {
    // RGB -> HSV (hue in degrees), textbook hexcone model.
    const float mx = std::max(rgb.r, std::max(rgb.g, rgb.b)), mn = std::min(rgb.r, std::min(rgb.g, rgb.b));
    const float delta = mx - mn;
    float h = 0.0f;
    if (delta > 0.0f) {
        if (mx == rgb.r) h = 60.0f * std::fmod((rgb.g - rgb.b) / delta + 6.0f, 6.0f);
        else if (mx == rgb.g) h = 60.0f * ((rgb.b - rgb.r) / delta + 2.0f);
        else h = 60.0f * ((rgb.r - rgb.g) / delta + 4.0f);
    }
    float s = mx > 0.0f ? delta / mx : 0.0f, v = mx;
    h = std::fmod(h + hueShiftDeg + 720.0f, 360.0f);
    s = std::clamp(s * saturation, 0.0f, 1.0f);
    v = std::clamp(v * value, 0.0f, 1.0f);
    // HSV -> RGB by sector.
    const float cc = v * s, hp = h / 60.0f, xx = cc * (1.0f - std::abs(std::fmod(hp, 2.0f) - 1.0f));
    glm::vec3 out;
    switch (int(hp) % 6) {
    case 0: out = {cc, xx, 0}; break;
    case 1: out = {xx, cc, 0}; break;
    case 2: out = {0, cc, xx}; break;
    case 3: out = {0, xx, cc}; break;
    case 4: out = {xx, 0, cc}; break;
    default: out = {cc, 0, xx}; break;
    }
    return out + glm::vec3(v - cc);
}

} // namespace penumbra
