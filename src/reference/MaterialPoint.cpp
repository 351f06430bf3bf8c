// SPDX-License-Identifier: MIT
#include "reference/MaterialPoint.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

constexpr float kTinyLength = 1e-6f; // as material.glsl: below it the unperturbed normal stays

// The Blinn-Phong terms of a metallic-roughness point (the engine's blinnPhongFromMetalRoughness).
void blinnPhongTerms(float metallic, float roughness, float& strength, float& shininess) {
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    const float r = std::max(roughness, 0.05f), r2 = r * r;
    shininess = std::clamp(2.0f / (r2 * r2) - 2.0f, 2.0f, 2048.0f);
    strength = (0.04f + (1.0f - 0.04f) * metallic) * (1.0f - roughness * 0.5f);
}

} // namespace

bool hasTextures(const ReferenceMaterial& m) {
    return m.baseColorTexture || m.normalTexture || m.metallicRoughnessTexture || m.emissiveTexture;
}

bool hasAlpha(const ReferenceMaterial& m) { return m.alpha != ReferenceAlpha::Opaque; }

float opacityAt(const ReferenceMaterial& m, glm::vec2 uv) {
    return m.baseColorTexture ? m.opacity * m.baseColorTexture->sampleAlpha(uv) : m.opacity;
}

bool surfacePresent(const ReferenceMaterial& m, float opacity, float u) {
    switch (m.alpha) {
    case ReferenceAlpha::Opaque: return true;
    case ReferenceAlpha::Mask: return !(opacity < m.alphaCutoff);
    case ReferenceAlpha::Blend: return u < opacity;
    }
    return true;
}

MaterialPoint evaluateMaterial(const ReferenceMaterial& m, glm::vec2 uv, glm::vec3 normal, glm::vec4 tangent) {
    MaterialPoint p;
    ReferenceMaterial& c = p.constants;
    c.albedo = m.albedo;
    c.specular = m.specular;
    c.shininess = m.shininess;
    c.model = m.model;
    c.metallic = m.metallic;
    c.roughness = m.roughness;
    p.opacity = m.opacity;
    if (m.baseColorTexture) {
        const glm::vec4 texel = m.baseColorTexture->sample(uv);
        c.albedo *= glm::vec3(texel);
        p.opacity *= texel.a;
    }
    p.normal = normal;
    if (m.normalTexture) {
        const glm::vec3 n = normal, tangentXyz(tangent);
        glm::vec3 t = tangentXyz - n * glm::dot(n, tangentXyz);
        const float tl = glm::length(t);
        if (tl > kTinyLength) {
            t /= tl;
            const glm::vec3 b = glm::cross(n, t) * (tangent.w < 0.0f ? -1.0f : 1.0f);
            glm::vec3 local = glm::vec3(m.normalTexture->sample(uv)) * 2.0f - 1.0f;
            local.x *= m.normalScale;
            local.y *= m.normalScale;
            const glm::vec3 perturbed = t * local.x + b * local.y + n * local.z;
            const float pl = glm::length(perturbed);
            if (pl > kTinyLength) p.normal = perturbed / pl;
        }
    }
    if (m.metallicRoughnessTexture) {
        const glm::vec4 mr = m.metallicRoughnessTexture->sample(uv);
        c.metallic *= mr.b;
        c.roughness *= mr.g;
        if (m.model == MaterialModel::BlinnPhong) blinnPhongTerms(c.metallic, c.roughness, c.specular, c.shininess);
    }
    glm::vec3 emitted = m.emissiveColor;
    if (m.emissiveTexture) emitted *= glm::vec3(m.emissiveTexture->sample(uv));
    p.emission = c.albedo * m.emissive + emitted;
    return p;
}

} // namespace penumbra
