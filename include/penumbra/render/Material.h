// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ResourceHandles.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace penumbra {

enum class CullMode : uint8_t { None, Back, Front };
// Mask: opaque, with fragments whose opacity is below alphaCutoff cut out (also from shadows).
enum class BlendMode : uint8_t { Opaque, Alpha, Mask };
enum class PassKind : uint8_t { Scene };
// Which vertex attributes the material's vertex shader reads.
enum class VertexLayout : uint8_t { Full, PositionOnly };

// A material is a pipeline (shaders + fixed-function description; shared by every material with
// the same description) plus its parameters.
struct MaterialDesc {
    std::string name = "material";
    std::string vertexShader = "scene.vert";
    std::string fragmentShader = "scene.frag";
    VertexLayout vertexLayout = VertexLayout::Full;
    CullMode cull = CullMode::Back;
    bool depthTest = true;
    bool depthWrite = true;
    BlendMode blend = BlendMode::Opaque;
    PassKind pass = PassKind::Scene;

    glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f}; // linear
    // ShadingModel::Pbr: glTF metallic-roughness (perceptual roughness; alpha = roughness^2).
    float metallic = 0.0f;
    float roughness = 0.5f;
    float occlusion = 1.0f; // the fraction of ambient light reaching the surface (times the texture's)
    // ShadingModel::BlinnPhong.
    float specularStrength = 0.5f;
    float shininess = 32.0f;
    float emissive = 0.0f;       // emitted radiance = albedo * emissive + emissiveColor * emissiveTexture
    glm::vec3 emissiveColor{0.0f};
    float alphaCutoff = 0.5f;    // BlendMode::Mask
    TextureHandle albedoTexture; // null: base colour only (sRGB, alpha = opacity)
    // Tangent-space normal map (linear RGB, glTF conventions: +Y up, scaled in xy by normalScale).
    TextureHandle normalTexture;
    float normalScale = 1.0f;
    // glTF metallic-roughness texture (linear; G = roughness, B = metalness), multiplying metallic
    // and roughness; under Blinn-Phong the products are mapped per pixel onto specularStrength
    // and shininess as blinnPhongFromMetalRoughness does (without it those two hold).
    TextureHandle metalRoughnessTexture;
    TextureHandle emissiveTexture; // sRGB; null: emissiveColor alone
    // glTF occlusion of ambient light (linear, R): 1 + occlusionStrength * (R - 1). PBR only.
    TextureHandle occlusionTexture;
    float occlusionStrength = 1.0f;
};

// The Blinn-Phong terms a metallic-roughness surface is drawn with: rougher means a wider, weaker
// highlight (2/a^2 - 2 with a = r^2 is the Blinn-Phong exponent usually equated with a Beckmann
// lobe of roughness r), and metals reflect more than dielectrics' 4 %. material.glsl has its twin.
struct BlinnPhongTerms {
    float specularStrength;
    float shininess;
};
BlinnPhongTerms blinnPhongFromMetalRoughness(float metallic, float roughness);
// The perceptual roughness whose GGX lobe a Blinn-Phong exponent stands for (the inverse of the
// mapping above: alpha^2 = 2 / (shininess + 2)), for materials authored with a shininess.
float roughnessFromShininess(float shininess);

} // namespace penumbra
