// SPDX-License-Identifier: MIT
#include "render/AtmosphereModel.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kMinAltitudeKm = 1e-3f;

float raySphere(glm::vec3 p, glm::vec3 d, float radius) {
    const float b = glm::dot(p, d), c = glm::dot(p, p) - radius * radius;
    const float disc = b * b - c;
    if (disc < 0.0f) return -1.0f;
    const float s = std::sqrt(disc), tNear = -b - s, tFar = -b + s;
    if (tNear >= 0.0f) return tNear;
    return tFar >= 0.0f ? tFar : -1.0f;
}

} // namespace

gpu::AtmosphereUniforms makeAtmosphereUniforms(const AtmosphereSettings& a, glm::vec3 camera, glm::vec3 sunRadiance,
                                               float sunAngularDiameterDeg) {
    gpu::AtmosphereUniforms u{};
    const float bottom = a.planetRadiusKm, top = a.planetRadiusKm + std::max(a.heightKm, 1e-3f);
    const float kmPerUnit = a.metresPerUnit * 1e-3f;
    u.radii = {bottom, top, kmPerUnit, 0.0f};
    constexpr float kPerMmToPerKm = 1e-3f;
    u.rayleigh = glm::vec4(a.rayleighScattering * kPerMmToPerKm, a.rayleighScaleHeightKm);
    u.mie = {a.mieScattering * kPerMmToPerKm, (a.mieScattering + a.mieAbsorption) * kPerMmToPerKm, a.mieScaleHeightKm,
             a.mieAnisotropy};
    u.ozone = glm::vec4(a.ozoneAbsorption * kPerMmToPerKm, 0.0f);
    u.ozoneLayer = {a.ozonePeakKm, std::max(a.ozoneHalfWidthKm, 1e-3f), 0.0f, 0.0f};
    u.groundAlbedo = glm::vec4(a.groundAlbedo, 0.0f);
    // Under the ground the camera is held just above it (the atmosphere has no inside there).
    const float altitude = std::max(camera.y * kmPerUnit, kMinAltitudeKm);
    // The world is flat (+Y is up everywhere): the planet lies under the camera wherever it is.
    u.camera = {0.0f, bottom + altitude, 0.0f, 0.0f};
    u.sunIlluminance = glm::vec4(sunRadiance * 3.14159265f, glm::radians(sunAngularDiameterDeg) * 0.5f);
    u.aerial = {std::max(a.aerialRangeKm, 1e-3f), float(std::max(a.aerialSlices, 1)), 0.0f, 0.0f};
    return u;
}

glm::vec3 sunTransmittance(const gpu::AtmosphereUniforms& u, glm::vec3 toSun) {
    const glm::vec3 p = glm::vec3(u.camera);
    const glm::vec3 d = glm::normalize(toSun);
    if (raySphere(p, d, u.radii.x) > 0.0f) return glm::vec3(0.0f);
    // From outside the atmosphere (a camera in space) the march starts where the ray enters it.
    const float tTop = raySphere(p, d, u.radii.y);
    if (tTop < 0.0f) return glm::vec3(1.0f);
    const bool inside = glm::length(p) < u.radii.y;
    const float b = glm::dot(p, d), disc = b * b - (glm::dot(p, p) - u.radii.y * u.radii.y);
    const float t0 = inside ? 0.0f : tTop, t1 = inside ? tTop : -b + std::sqrt(std::max(disc, 0.0f));
    constexpr int kSteps = 64;
    const float dt = (t1 - t0) / kSteps;
    glm::vec3 depth{0.0f};
    for (int i = 0; i < kSteps; ++i) {
        const float h = std::max(glm::length(p + d * (t0 + (float(i) + 0.5f) * dt)) - u.radii.x, 0.0f);
        const float ozone = std::max(0.0f, 1.0f - std::abs(h - u.ozoneLayer.x) / u.ozoneLayer.y);
        depth += (glm::vec3(u.rayleigh) * std::exp(-h / u.rayleigh.w) + glm::vec3(u.mie.y * std::exp(-h / u.mie.z)) +
                  glm::vec3(u.ozone) * ozone) *
                 dt;
    }
    return glm::exp(-depth);
}

AtmosphereParams atmosphereParams(const AtmosphereSettings& a) {
    AtmosphereParams p;
    p.bottomRadius = double(a.planetRadiusKm) * 1e3;
    p.topRadius = double(a.planetRadiusKm + a.heightKm) * 1e3;
    p.rayleighScattering = glm::dvec3(a.rayleighScattering) * 1e-6;
    p.rayleighScaleHeight = double(a.rayleighScaleHeightKm) * 1e3;
    p.mieScattering = double(a.mieScattering) * 1e-6;
    p.mieExtinction = double(a.mieScattering + a.mieAbsorption) * 1e-6;
    p.mieScaleHeight = double(a.mieScaleHeightKm) * 1e3;
    p.mieAnisotropy = a.mieAnisotropy;
    p.ozoneAbsorption = glm::dvec3(a.ozoneAbsorption) * 1e-6;
    p.ozoneCenterAltitude = double(a.ozonePeakKm) * 1e3;
    p.ozoneHalfWidth = double(a.ozoneHalfWidthKm) * 1e3;
    p.groundAlbedo = glm::dvec3(a.groundAlbedo);
    return p;
}

bool aerialPerspectiveNeeded(const AtmosphereSettings& a, glm::vec3 camera, glm::vec3 boundsMin, glm::vec3 boundsMax) {
    if (a.aerialPerspective == 1) return true;
    if (a.aerialPerspective == 2) return false;
    const glm::vec3 farthest = glm::max(glm::abs(boundsMin - camera), glm::abs(boundsMax - camera));
    return glm::length(farthest) * a.metresPerUnit > 1000.0f;
}

} // namespace penumbra
