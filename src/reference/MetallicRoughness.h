// SPDX-License-Identifier: MIT
#pragma once
// The glTF 2.0 metallic-roughness material written from its definitions, not from the shaders
// it checks: specular F D V with Schlick's F (f0 = mix(0.04, base, metallic)), GGX D and
// height-correlated Smith V, alpha = roughness^2 with roughness >= 0.045; with energy
// compensation scaled by 1 + f0 (1 / E - 1), E the directional albedo of D V alone (F = 1), as
// Filament does. Diffuse: Lambert c_diff (1 - E_spec(V)) / pi with c_diff = (1 - metallic) base
// and E_spec(V) the specular lobe's directional albedo toward the viewer: the light the specular
// layer does not reflect. (glTF's own c_diff (1 - F(V.H)) reflects up to 1.7 times what a white
// smooth dielectric receives at grazing views; this form never exceeds 1.) E and E_spec come from
// deterministic quadrature over the hemisphere, tabulated over the view cosine on construction.
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace penumbra {

class MetallicRoughnessTable;

class MetallicRoughnessLobe {
public:
    MetallicRoughnessLobe(const ReferenceMaterial& material, bool energyCompensation);
    // This lobe's roughness (its tables) with another base colour and metalness: a textured
    // base colour's point, at the cost of a copy instead of a quadrature.
    MetallicRoughnessLobe withBase(glm::vec3 base, float metallic) const;

    // pi f(l, v) N.L: the radiance reflected toward v per unit radiance from l in the engine's
    // convention (a white Lambertian surface facing a light reflects its radiance). Unit vectors.
    glm::vec3 direct(glm::vec3 n, glm::vec3 l, glm::vec3 v) const;
    // The integral of f N.L over the hemisphere: what a uniform environment of radiance 1 reflects
    // toward v (the directional albedo).
    glm::vec3 ambient(glm::vec3 n, glm::vec3 v) const;
    // Directional albedo of the uncompensated specular lobe with F = 1, at a view cosine.
    float specularAlbedoF1(float nv) const;
    // Directional albedo of the specular lobe as shaded (Fresnel and compensation included).
    glm::vec3 specularAlbedo(float nv) const;
    // The factor the specular lobe is scaled by (1 without compensation).
    glm::vec3 compensation(float nv) const;
    // The specular lobe without F: D V.
    float dv(float nl, float nv, float nh) const;
    // At exactly the view cosine nv: the directional albedo of D V (F = 1) and its part weighted
    // by (1 - V.H)^5, by a midpoint rule over thetaSteps x phiSteps half vectors.
    static glm::dvec2 specularIntegrals(float nv, float alpha, int thetaSteps, int phiSteps);

    glm::vec3 f0() const { return mF0; }
    glm::vec3 diffuseColor() const { return mDiffuse; }
    float alpha() const { return mAlpha; }

    static constexpr int kTableSize = 64;

private:
    friend class MetallicRoughnessTable;
    MetallicRoughnessLobe() = default;
    void setBase(glm::vec3 base, float metallic);
    float table(const std::array<float, kTableSize>& t, float nv) const;

    glm::vec3 mDiffuse{0.0f};
    glm::vec3 mF0{0.04f};
    float mAlpha = 0.25f;
    bool mCompensate = true;
    // Over nv at (i + 0.5) / kTableSize: E with F = 1 and its part weighted by (1 - V.H)^5.
    std::array<float, kTableSize> mE{}, mEFc{};
};

// The lobe's tables over perceptual roughness (kLevels levels from 0.045 to 1, linear between
// them), for materials whose roughness varies per texel; built by the same quadrature at
// kThetaSteps x kPhiSteps half vectors per entry.
class MetallicRoughnessTable {
public:
    explicit MetallicRoughnessTable(bool energyCompensation);
    MetallicRoughnessLobe lobe(glm::vec3 base, float metallic, float roughness) const;

    static constexpr int kLevels = 48;
    static constexpr int kThetaSteps = 128;
    static constexpr int kPhiSteps = 32;

private:
    bool mCompensate = true;
    std::vector<std::array<float, MetallicRoughnessLobe::kTableSize>> mE, mEFc; // by level
};

} // namespace penumbra
