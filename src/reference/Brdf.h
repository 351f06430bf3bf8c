// SPDX-License-Identifier: MIT
#pragma once
// The path tracer's reflection models, written from their definitions:
// - MetallicRoughness: Lambert (1 - metallic) * baseColor / pi plus Filament's specular lobe
//   D * V * F with GGX D, height-correlated Smith V and Schlick F (f0 = 0.04 for dielectrics,
//   baseColor for metals, f90 = 1); alpha = roughness^2, roughness clamped to at least 0.045.
//   Given the material's MetallicRoughnessLobe, the material as the engine defines it: the lobe
//   energy-compensated and the diffuse scaled by 1 - E_spec(wo) (MetallicRoughness.h).
// - BlinnPhong: albedo / pi plus specular * (s + 8) / (8 pi) * (N.H)^s, the usual normalised
//   form of the seed's model. The factor is approximate: at normal view the lobe's directional
//   albedo is 1.0625 (s = 4), 1.046 (s = 32), 1.0075 (s = 256), at most 1.0752 (s = 8.8), and
//   it is lower at the oblique views tested (tests/reference/BrdfTests.cpp). So the material
//   reflects at most what it receives while albedo + 1.0752 * specular <= 1.
// Directions are unit vectors pointing away from the surface; f is 0 unless both lie above the
// shading normal.
#include "reference/MetallicRoughness.h"
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <optional>

namespace penumbra {

struct BrdfSample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f}; // f * cos(theta_i) / pdf
    float pdf = 0.0f;       // solid angle density of wi under sample()
};

class Brdf {
public:
    // `lobe` (may be null; used only for MetallicRoughness) must outlive the Brdf.
    explicit Brdf(const ReferenceMaterial& material, const MetallicRoughnessLobe* lobe = nullptr);

    glm::vec3 eval(glm::vec3 n, glm::vec3 wo, glm::vec3 wi) const;
    // Density of sample() producing wi.
    float pdf(glm::vec3 n, glm::vec3 wo, glm::vec3 wi) const;
    // Picks the diffuse or the specular lobe, then a direction from it; nullopt when the
    // direction falls below the surface or carries nothing.
    std::optional<BrdfSample> sample(glm::vec3 n, glm::vec3 wo, glm::vec3 u) const;

private:
    float specularDensity(float nh, float woh) const; // pdf of wi through the half vector
    glm::vec3 specular(float nl, float nv, float nh, float vh) const;

    MaterialModel mModel;
    const MetallicRoughnessLobe* mLobe = nullptr;
    glm::vec3 mDiffuse{0.0f}; // reflectance; f_d = mDiffuse / pi
    glm::vec3 mF0{0.0f};      // MetallicRoughness
    float mAlpha = 1.0f;      // MetallicRoughness
    float mStrength = 0.0f;   // BlinnPhong specular
    float mExponent = 1.0f;   // BlinnPhong shininess
    float mSpecularChance = 0.0f;
};

} // namespace penumbra
