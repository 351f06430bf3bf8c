// SPDX-License-Identifier: MIT
#include "reference/MetallicRoughness.h"

#include "reference/Sampling.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kMinRoughness = 0.045f;
constexpr int kThetaSteps = 256; // quadrature points per dimension
constexpr int kPhiSteps = 64;

float fresnelWeight(float vh) {
    const float m = 1.0f - std::clamp(vh, 0.0f, 1.0f);
    return m * m * m * m * m;
}

} // namespace

MetallicRoughnessLobe::MetallicRoughnessLobe(const ReferenceMaterial& material, bool energyCompensation)
    : mCompensate(energyCompensation) {
    setBase(material.albedo, material.metallic);
    const float roughness = std::clamp(material.roughness, kMinRoughness, 1.0f);
    mAlpha = roughness * roughness;
    for (int k = 0; k < kTableSize; ++k) {
        const float nv = (float(k) + 0.5f) / float(kTableSize);
        const glm::dvec2 e = specularIntegrals(nv, mAlpha, kThetaSteps, kPhiSteps);
        mE[size_t(k)] = float(e.x);
        mEFc[size_t(k)] = float(e.y);
    }
}

void MetallicRoughnessLobe::setBase(glm::vec3 baseColor, float metalness) {
    const glm::vec3 base = glm::max(baseColor, glm::vec3(0.0f));
    const float metallic = std::clamp(metalness, 0.0f, 1.0f);
    mDiffuse = (1.0f - metallic) * base;
    mF0 = glm::mix(glm::vec3(0.04f), base, metallic);
}

MetallicRoughnessLobe MetallicRoughnessLobe::withBase(glm::vec3 base, float metallic) const {
    MetallicRoughnessLobe copy = *this;
    copy.setBase(base, metallic);
    return copy;
}

MetallicRoughnessTable::MetallicRoughnessTable(bool energyCompensation) : mCompensate(energyCompensation) {
    mE.resize(kLevels);
    mEFc.resize(kLevels);
    for (int level = 0; level < kLevels; ++level) {
        const float roughness = kMinRoughness + (1.0f - kMinRoughness) * float(level) / float(kLevels - 1);
        const float alpha = roughness * roughness;
        for (int k = 0; k < MetallicRoughnessLobe::kTableSize; ++k) {
            const float nv = (float(k) + 0.5f) / float(MetallicRoughnessLobe::kTableSize);
            const glm::dvec2 e = MetallicRoughnessLobe::specularIntegrals(nv, alpha, kThetaSteps, kPhiSteps);
            mE[size_t(level)][size_t(k)] = float(e.x);
            mEFc[size_t(level)][size_t(k)] = float(e.y);
        }
    }
}

MetallicRoughnessLobe MetallicRoughnessTable::lobe(glm::vec3 base, float metallic, float roughness) const {
    MetallicRoughnessLobe out;
    out.mCompensate = mCompensate;
    out.setBase(base, metallic);
    const float r = std::clamp(roughness, kMinRoughness, 1.0f);
    out.mAlpha = r * r;
    const float x = (r - kMinRoughness) / (1.0f - kMinRoughness) * float(kLevels - 1);
    const int i0 = std::clamp(int(x), 0, kLevels - 2);
    const float f = std::clamp(x - float(i0), 0.0f, 1.0f);
    for (size_t k = 0; k < size_t(MetallicRoughnessLobe::kTableSize); ++k) {
        out.mE[k] = mE[size_t(i0)][k] * (1.0f - f) + mE[size_t(i0) + 1][k] * f;
        out.mEFc[k] = mEFc[size_t(i0)][k] * (1.0f - f) + mEFc[size_t(i0) + 1][k] * f;
    }
    return out;
}

// The half vector's polar angle through the inverse of GGX's D cos(theta_h) distribution, t
// uniform: D cos dw_h = dt dphi / (2 pi), and dw_l = 4 V.H dw_h.
glm::dvec2 MetallicRoughnessLobe::specularIntegrals(float nv, float alpha, int thetaSteps, int phiSteps) {
    const double a2 = double(alpha) * alpha;
    const double cv = std::clamp(double(nv), 1e-4, 1.0), sv = std::sqrt(std::max(0.0, 1.0 - cv * cv));
    double e = 0.0, eFc = 0.0;
    for (int i = 0; i < thetaSteps; ++i) {
        const double t = (double(i) + 0.5) / double(thetaSteps);
        const double cosH = std::sqrt((1.0 - t) / (1.0 + (a2 - 1.0) * t));
        const double sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = 2.0 * double(kPi) * (double(j) + 0.5) / double(phiSteps);
            const double vh = sv * sinH * std::cos(phi) + cv * cosH;
            const double nl = 2.0 * vh * cosH - cv;
            if (!(nl > 0.0) || !(vh > 0.0)) continue;
            const double gv = nl * std::sqrt(cv * cv * (1.0 - a2) + a2);
            const double gl = cv * std::sqrt(nl * nl * (1.0 - a2) + a2);
            const double w = 4.0 * (0.5 / (gv + gl)) * nl * vh / cosH;
            const double m = 1.0 - vh;
            e += w;
            eFc += w * (m * m * m * m * m);
        }
    }
    return glm::dvec2(e, eFc) / (double(thetaSteps) * phiSteps);
}

float MetallicRoughnessLobe::table(const std::array<float, kTableSize>& t, float nv) const {
    const float x = std::clamp(nv, 0.0f, 1.0f) * float(kTableSize) - 0.5f;
    const int i0 = std::clamp(int(std::floor(x)), 0, kTableSize - 1);
    const int i1 = std::min(i0 + 1, kTableSize - 1);
    const float f = std::clamp(x - float(i0), 0.0f, 1.0f);
    return t[size_t(i0)] * (1.0f - f) + t[size_t(i1)] * f;
}

float MetallicRoughnessLobe::specularAlbedoF1(float nv) const { return table(mE, nv); }

glm::vec3 MetallicRoughnessLobe::compensation(float nv) const {
    if (!mCompensate) return glm::vec3(1.0f);
    return glm::vec3(1.0f) + mF0 * (1.0f / std::max(specularAlbedoF1(nv), 1e-3f) - 1.0f);
}

float MetallicRoughnessLobe::dv(float nl, float nv, float nh) const {
    const float a2 = mAlpha * mAlpha;
    const float k = nh * nh * (a2 - 1.0f) + 1.0f;
    const float d = a2 / (kPi * k * k);
    const float gv = nl * std::sqrt(nv * nv * (1.0f - a2) + a2);
    const float gl = nv * std::sqrt(nl * nl * (1.0f - a2) + a2);
    return d * 0.5f / (gv + gl);
}

glm::vec3 MetallicRoughnessLobe::direct(glm::vec3 n, glm::vec3 l, glm::vec3 v) const {
    const float nl = glm::dot(n, l);
    if (!(nl > 0.0f)) return glm::vec3(0.0f);
    const float nv = std::max(glm::dot(n, v), 1e-4f);
    const glm::vec3 h = glm::normalize(l + v);
    const glm::vec3 f = mF0 + (glm::vec3(1.0f) - mF0) * fresnelWeight(glm::dot(v, h));
    const glm::vec3 fr = mDiffuse * (glm::vec3(1.0f) - specularAlbedo(nv)) / kPi +
                         f * dv(nl, nv, std::max(glm::dot(n, h), 0.0f)) * compensation(nv);
    return kPi * fr * nl;
}

glm::vec3 MetallicRoughnessLobe::specularAlbedo(float nv) const {
    const float e = table(mE, nv), eFc = table(mEFc, nv);
    // Schlick's F = f0 (1 - Fc) + Fc: the lobe reflects f0 (E - E_Fc) + E_Fc.
    return (mF0 * (e - eFc) + glm::vec3(eFc)) * compensation(nv);
}

glm::vec3 MetallicRoughnessLobe::ambient(glm::vec3 n, glm::vec3 v) const {
    const glm::vec3 specular = specularAlbedo(std::clamp(glm::dot(n, v), 0.0f, 1.0f));
    return mDiffuse * (glm::vec3(1.0f) - specular) + specular;
}

} // namespace penumbra
