// SPDX-License-Identifier: MIT
#include "reference/Brdf.h"

#include "reference/Sampling.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kMinRoughness = 0.045f;
constexpr float kMinSpecularChance = 0.1f;

float ggxD(float nh, float alpha) {
    const float a2 = alpha * alpha;
    const float k = nh * nh * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * k * k);
}

float smithVisibility(float nl, float nv, float alpha) {
    const float a2 = alpha * alpha;
    const float gv = nl * std::sqrt(nv * nv * (1.0f - a2) + a2);
    const float gl = nv * std::sqrt(nl * nl * (1.0f - a2) + a2);
    return 0.5f / (gv + gl);
}

glm::vec3 schlick(glm::vec3 f0, float vh) {
    const float m = 1.0f - std::clamp(vh, 0.0f, 1.0f);
    const float m2 = m * m;
    return f0 + (glm::vec3(1.0f) - f0) * (m2 * m2 * m);
}

} // namespace

Brdf::Brdf(const ReferenceMaterial& material, const MetallicRoughnessLobe* lobe)
    : mModel(material.model), mLobe(material.model == MaterialModel::MetallicRoughness ? lobe : nullptr) {
    const glm::vec3 base = glm::max(material.albedo, glm::vec3(0.0f));
    float specularWeight = 0.0f;
    if (mModel == MaterialModel::MetallicRoughness) {
        const float metallic = std::clamp(material.metallic, 0.0f, 1.0f);
        const float roughness = std::clamp(material.roughness, kMinRoughness, 1.0f);
        mDiffuse = (1.0f - metallic) * base;
        mF0 = glm::mix(glm::vec3(0.04f), base, metallic);
        mAlpha = roughness * roughness;
        specularWeight = luminance(mF0);
    } else {
        mDiffuse = base;
        mStrength = std::max(material.specular, 0.0f);
        mExponent = std::max(material.shininess, 0.0f);
        specularWeight = mStrength;
    }
    const float diffuseWeight = luminance(mDiffuse);
    if (specularWeight <= 0.0f) mSpecularChance = 0.0f;
    else if (diffuseWeight <= 0.0f) mSpecularChance = 1.0f;
    else mSpecularChance = std::clamp(specularWeight / (specularWeight + diffuseWeight), kMinSpecularChance,
                                      1.0f - kMinSpecularChance);
}

glm::vec3 Brdf::specular(float nl, float nv, float nh, float vh) const {
    if (mModel == MaterialModel::MetallicRoughness)
        return ggxD(nh, mAlpha) * smithVisibility(nl, nv, mAlpha) * schlick(mF0, vh);
    return glm::vec3(mStrength * (mExponent + 8.0f) / (8.0f * kPi) * std::pow(nh, mExponent));
}

float Brdf::specularDensity(float nh, float woh) const {
    if (!(woh > 0.0f)) return 0.0f;
    const float halfDensity = mModel == MaterialModel::MetallicRoughness
                                  ? ggxD(nh, mAlpha) * nh
                                  : (mExponent + 1.0f) / (2.0f * kPi) * std::pow(nh, mExponent);
    return halfDensity / (4.0f * woh);
}

glm::vec3 Brdf::eval(glm::vec3 n, glm::vec3 wo, glm::vec3 wi) const {
    const float nl = glm::dot(n, wi), nv = glm::dot(n, wo);
    if (!(nl > 0.0f) || !(nv > 0.0f)) return glm::vec3(0.0f);
    glm::vec3 f = mDiffuse / kPi;
    // The diffuse layer gets what the specular one does not reflect toward the viewer.
    if (mLobe) f *= glm::vec3(1.0f) - mLobe->specularAlbedo(nv);
    if (mSpecularChance > 0.0f) {
        const glm::vec3 h = glm::normalize(wi + wo);
        glm::vec3 s = specular(nl, nv, std::max(glm::dot(n, h), 0.0f), glm::dot(wo, h));
        if (mLobe) s *= mLobe->compensation(nv);
        f += s;
    }
    return f;
}

float Brdf::pdf(glm::vec3 n, glm::vec3 wo, glm::vec3 wi) const {
    const float nl = glm::dot(n, wi), nv = glm::dot(n, wo);
    if (!(nl > 0.0f) || !(nv > 0.0f)) return 0.0f;
    float density = (1.0f - mSpecularChance) * nl / kPi;
    if (mSpecularChance > 0.0f) {
        const glm::vec3 h = glm::normalize(wi + wo);
        density += mSpecularChance * specularDensity(std::max(glm::dot(n, h), 0.0f), glm::dot(wo, h));
    }
    return density;
}

std::optional<BrdfSample> Brdf::sample(glm::vec3 n, glm::vec3 wo, glm::vec3 u) const {
    if (!(glm::dot(n, wo) > 0.0f)) return std::nullopt;
    const Frame frame(n);
    BrdfSample s;
    if (u.z >= mSpecularChance) {
        s.wi = frame.toWorld(sampleCosineHemisphere({u.x, u.y}));
    } else {
        float cosTheta;
        if (mModel == MaterialModel::MetallicRoughness) {
            const float a2 = mAlpha * mAlpha;
            cosTheta = std::sqrt(std::max(0.0f, (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x)));
        } else {
            cosTheta = std::pow(u.x, 1.0f / (mExponent + 1.0f));
        }
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 2.0f * kPi * u.y;
        const glm::vec3 h = frame.toWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta});
        s.wi = 2.0f * glm::dot(wo, h) * h - wo;
    }
    const float nl = glm::dot(n, s.wi);
    if (!(nl > 0.0f)) return std::nullopt;
    s.wi = glm::normalize(s.wi);
    s.pdf = pdf(n, wo, s.wi);
    if (!(s.pdf > 0.0f) || !std::isfinite(s.pdf)) return std::nullopt;
    s.weight = eval(n, wo, s.wi) * (glm::dot(n, s.wi) / s.pdf);
    return s;
}

} // namespace penumbra
