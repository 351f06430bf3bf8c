// SPDX-License-Identifier: MIT
#pragma once
// CPU reference of what the engine's shaders compute; GPU tests compare rendered pixels to it.
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

namespace penumbra {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
};

// Ray through the centre of pixel (px, py) under Vulkan conventions: NDC x = -1 is the left
// column, y = -1 is row 0 (top), depth 0..1. Origin on the near plane, direction normalised.
// Requires a finite far plane (ndc z = 1 must unproject to a finite point).
Ray cameraRay(const glm::mat4& invViewProj, uint32_t px, uint32_t py, uint32_t width, uint32_t height);

// Nearest hit distance t > 1e-4 along ray.direction (in units of its length).
std::optional<float> intersectSphere(const Ray& ray, glm::vec3 centre, float radius);
// Plane y = height, hit from either side.
std::optional<float> intersectPlaneY(const Ray& ray, float height);
// Box spanning -halfExtents..halfExtents in the local space of boxWorld (which may scale).
// outNormalWorld receives the unit outward normal of the face hit.
std::optional<float> intersectBox(const Ray& ray, const glm::mat4& boxWorld, glm::vec3 halfExtents,
                                  glm::vec3* outNormalWorld = nullptr);

struct BlinnPhongInput {
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec3 toLight{0.0f, 1.0f, 0.0f};
    glm::vec3 toViewer{0.0f, 1.0f, 0.0f};
    glm::vec3 albedo{1.0f};
    glm::vec3 sunColor{1.0f};
    glm::vec3 ambientColor{0.0f};
    float sunIntensity = 1.0f;
    float specularStrength = 0.0f;
    float shininess = 32.0f;
    float shadow = 1.0f; // lit fraction, 0..1
};

// ambient * albedo + shadow * sun * intensity * (albedo * N.L + (N.L > 0 ? strength * (N.H)^shininess : 0))
glm::vec3 blinnPhong(const BlinnPhongInput& in);

// clamp((x(2.51x + 0.03)) / (x(2.43x + 0.59) + 0.14), 0, 1)
float acesNarkowicz(float x);
// Per channel x(1 + x / w^2) / (1 + x).
glm::vec3 reinhardExtended(glm::vec3 c, float whitePoint);
// Exact IEC 61966-2-1 piecewise transfer functions.
float linearToSrgb(float linear);
float srgbToLinear(float srgb);
// round(clamp(v, 0, 1) * 255); NaN gives 0.
uint8_t toUnorm8(float v);
// What the post pass shows with the ACES tone mapper: sRGB-encoded ACES(hdr * 2^exposureEv).
glm::vec3 displayedColor(glm::vec3 hdr, float exposureEv);

// Hable (Uncharted 2) filmic curve with A..F = 0.15, 0.50, 0.10, 0.20, 0.02, 0.30, divided by the
// curve at the white point, clamped to [0, 1].
glm::vec3 hableFilmic(glm::vec3 c, float whitePoint);
// Khronos PBR Neutral tone mapper (reference implementation of the 2024 specification).
glm::vec3 khronosPbrNeutral(glm::vec3 c);
// HSV grading: hue rotated by degrees, saturation and value scaled (clamped to [0, 1]).
glm::vec3 gradeHsv(glm::vec3 rgb, float hueShiftDeg, float saturation, float value);

} // namespace penumbra
