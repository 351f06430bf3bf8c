// SPDX-License-Identifier: MIT
#pragma once
// Renderer-independent scene for the CPU reference renderer: plain data in world space except
// for mesh vertices, which are in object space and placed by `world`.
#include "penumbra/core/MeshData.h"
#include "reference/ReferenceTexture.h"

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace penumbra {

// Which BRDF a material reflects with (MetallicRoughness.h, ReferenceLighting.h; Brdf.h for the
// path tracer).
enum class MaterialModel { BlinnPhong, MetallicRoughness };

// How a material's opacity (opacity x the base colour texture's alpha) acts. Mask: a point whose
// opacity is below alphaCutoff is not there for any ray. Blend: the path tracer finds the surface
// with probability opacity (stochastic transparency, the expected value of one over-blended
// layer); ReferenceRenderer composites one layer over what lies behind. Meshes only: spheres and
// planes are opaque whatever their material says.
enum class ReferenceAlpha : uint8_t { Opaque, Mask, Blend };

struct ReferenceMaterial {
    glm::vec3 albedo{0.8f}; // linear; the base colour for MetallicRoughness
    float specular = 0.5f;  // Blinn-Phong specular strength
    float shininess = 32.0f;
    float emissive = 0.0f;  // adds albedo * emissive
    MaterialModel model = MaterialModel::BlinnPhong;
    float metallic = 0.0f;  // MetallicRoughness only, 0..1
    float roughness = 0.5f; // MetallicRoughness only: perceptual roughness 0..1 (alpha = roughness^2)
    // Textures and alpha, as shaders/include/material.glsl reads them (meshes only; a sphere or
    // plane has no uv). Each texture multiplies the matching factor; null: the factor alone.
    float opacity = 1.0f;
    ReferenceAlpha alpha = ReferenceAlpha::Opaque;
    float alphaCutoff = 0.5f;
    glm::vec3 emissiveColor{0.0f}; // emitted radiance = albedo * emissive + emissiveColor * emissiveTexture.rgb
    float normalScale = 1.0f;      // scales the normal map's tangent-space x and y
    std::shared_ptr<const ReferenceTexture> baseColorTexture;  // sRGB; rgb x albedo, a x opacity
    std::shared_ptr<const ReferenceTexture> normalTexture;     // linear, tangent space (glTF: +Y up)
    std::shared_ptr<const ReferenceTexture> metallicRoughnessTexture; // linear; G x roughness, B x metallic
    std::shared_ptr<const ReferenceTexture> emissiveTexture;   // sRGB
    // The glTF occlusion texture is not read: it stands in for the ambient light the path tracer
    // computes, so the ground truth must not have it.
};

// Triangle mesh; counter-clockwise front faces as the GPU culls them (after `world`, so a
// mirroring transform flips which side is front, as rasterization does).
struct ReferenceMesh {
    MeshData mesh;
    glm::mat4 world{1.0f};
    ReferenceMaterial material;
    bool castShadows = true;
};

struct ReferenceSphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    ReferenceMaterial material;
    bool castShadows = true;
};

// Infinite plane y = height, visible from both sides.
struct ReferencePlane {
    float height = 0.0f;
    ReferenceMaterial material;
    bool castShadows = true;
};

struct ReferenceSun {
    glm::vec3 toSun{0.0f, 1.0f, 0.0f}; // unit vector toward the sun
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    // Path tracer only: the sun is a disc of this angular diameter, as bright as the point sun
    // on a surface facing it; 0 is a direction (ReferenceRenderer's hard sun).
    float angularDiameterDeg = 0.53f;
};

// Radiance color * intensity * attenuation(d), with
// attenuation = clamp(1 - (d / range)^4, 0, 1)^2 / (d^2 + 1).
struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 10.0f;
};

// As PointLight, times smoothstep(cosOuter, cosInner, dot(direction, -toLight)).
struct SpotLight {
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // unit vector along the cone's axis
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 10.0f;
    float cosInner = 0.95f; // full intensity inside this cone
    float cosOuter = 0.9f;  // no light outside this one
};

struct ReferenceScene {
    std::vector<ReferenceMesh> meshes;
    std::vector<ReferenceSphere> spheres;
    std::vector<ReferencePlane> planes;
    ReferenceSun sun;
    glm::vec3 ambient{0.0f}; // already scaled by the ambient intensity
    // MetallicRoughness materials' specular lobe keeps the energy single scattering loses.
    bool energyCompensation = true;
    std::vector<PointLight> pointLights;
    std::vector<SpotLight> spotLights;
    // Vulkan conventions as SceneView: clip depth 0..1, Y flipped (row 0 at the top). The far
    // plane must be finite.
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
};

} // namespace penumbra
