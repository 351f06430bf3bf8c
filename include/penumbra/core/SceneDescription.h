// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// The scene file format version this build writes and the newest it reads.
// 2: materials are physically based (metallic, roughness, occlusion); version 1 files get the
// roughness their shininess stands for.
// 3: `model` entries are loaded (with per-node `overrides`); entities carry `light` and `camera`.
inline constexpr int kSceneFormatVersion = 3;

enum class PrimitiveKind : uint8_t { Cube, Sphere, Plane, Quad, Heightmap };

// One term of a "waves" height function:
// amplitude * sin(sinFrequency.x * u + sinFrequency.y * v) * cos(cosFrequency.x * u + cosFrequency.y * v),
// with u, v in [0,1] across the grid (radians per unit of u and v).
struct HeightWave {
    float amplitude = 1.0f;
    glm::vec2 sinFrequency{0.0f};
    glm::vec2 cosFrequency{0.0f};
    bool operator==(const HeightWave&) const = default;
};

// "flat" (height 0) or "waves" (the sum of `waves`).
struct HeightFunctionDescription {
    std::string name = "flat";
    std::vector<HeightWave> waves;
    bool operator==(const HeightFunctionDescription&) const = default;
};

// A procedural mesh (see hierarchy/Primitives.h). Only the fields of `kind` are used:
// Cube: size. Sphere: radius, segments, rings. Plane: sizeX, sizeZ, subdivisions.
// Quad: sizeX, sizeY. Heightmap: cellsX, cellsZ, sizeX, sizeZ, heightScale * height(u, v).
struct PrimitiveDescription {
    PrimitiveKind kind = PrimitiveKind::Cube;
    float size = 1.0f;
    float radius = 0.5f;
    uint32_t segments = 32;
    uint32_t rings = 16;
    float sizeX = 1.0f;
    float sizeY = 1.0f;
    float sizeZ = 1.0f;
    uint32_t subdivisions = 1;
    uint32_t cellsX = 64;
    uint32_t cellsZ = 64;
    float heightScale = 1.0f;
    HeightFunctionDescription height;
    bool operator==(const PrimitiveDescription&) const = default;
};

enum class MaterialCull : uint8_t { Back, None, Front };
enum class MaterialBlend : uint8_t { Opaque, Alpha, Mask };

struct MaterialDescription {
    std::string name = "material";
    glm::vec3 baseColor{0.8f}; // linear
    float opacity = 1.0f;
    float metallic = 0.0f;  // PBR, [0, 1]
    float roughness = 0.5f; // PBR, perceptual, [0, 1]
    float occlusion = 1.0f; // PBR: the fraction of ambient light that reaches the surface, [0, 1]
    float specular = 0.5f;  // Blinn-Phong
    float shininess = 32.0f;
    float emissive = 0.0f;
    std::string albedoTexture; // relative to the scene file's folder (or absolute); empty: none
    MaterialCull cull = MaterialCull::Back;
    MaterialBlend blend = MaterialBlend::Opaque;
    float alphaCutoff = 0.5f; // MaterialBlend::Mask: opacity below it is cut out
    bool operator==(const MaterialDescription&) const = default;
};

enum class LightKind : uint8_t { Directional, Point, Spot };

// A light component (hierarchy Light); directional and spot lights shine along the entity's -Z.
struct LightDescription {
    LightKind type = LightKind::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 10.0f;
    float innerConeRadians = 0.3f;
    float outerConeRadians = 0.5f;
    bool operator==(const LightDescription&) const = default;
};

// A camera component (hierarchy Camera) on an entity of the scene's own.
struct CameraComponentDescription {
    float verticalFovRadians = 1.04719755f; // 60 degrees
    float nearPlane = 0.05f;
    float farPlane = 500.0f;
    bool operator==(const CameraComponentDescription&) const = default;
};

// What the editor changed on one entity that a `model` entry made: the model's node `node`
// (glTF node index), or with primitive >= 0 the child entity made for that primitive of the
// node's mesh. Unset fields keep what the model says.
struct ModelNodeOverride {
    uint32_t node = 0;
    int primitive = -1;
    std::string nodeName; // the node's name when saved; a mismatch on load skips the override
    bool transform = false; // the fields below replace the node's local transform
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    std::optional<glm::vec3> rotationDegrees;
    glm::vec3 scale{1.0f};
    int material = -1; // index into SceneDescription::materials; -1: the model's material
    std::optional<bool> visible;     // false: the node's mesh is not drawn
    std::optional<bool> castShadows;
    bool operator==(const ModelNodeOverride&) const = default;
};

struct EntityDescription {
    std::string name;
    int parent = -1; // index into SceneDescription::entities, smaller than this entity's; -1: root
    glm::vec3 position{0.0f};
    // When rotationDegrees is set it is the rotation (and what is written back); otherwise
    // `rotation` (w, x, y, z; need not be normalised) is.
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    std::optional<glm::vec3> rotationDegrees; // Euler XYZ: about X first, then Y, then Z (fixed axes)
    glm::vec3 scale{1.0f};
    bool hasTransform = true; // false ("transform": null): the entity has no Transform component
    std::optional<PrimitiveDescription> primitive;
    std::string model; // glTF path relative to the scene file (or absolute), loaded under the entity
    std::vector<ModelNodeOverride> overrides; // only with `model`
    int material = -1; // index into SceneDescription::materials; -1: a default material
    bool castShadows = true;
    std::optional<LightDescription> light;
    std::optional<CameraComponentDescription> camera;
    bool operator==(const EntityDescription&) const = default;
};

// The orbit camera's start.
struct CameraDescription {
    glm::vec3 focus{0.0f};
    float distance = 10.0f;
    float yawDeg = 40.0f;
    float pitchDeg = -25.0f;
    bool operator==(const CameraDescription&) const = default;
};

// What a scene file says, before anything is created from it.
// The accuracy a scene asks for, against the CPU reference renderer (quality.auto picks the
// cheapest measured settings that meet it). Negative: no bound.
struct QualityBudget {
    float maxShadowMisclassification = -1.0f; // fraction of pixels lit/shadowed unlike the reference
    float minPsnrDb = -1.0f;                  // linear HDR PSNR over the pixels the scene covers
    bool operator==(const QualityBudget&) const = default;
};

struct SceneDescription {
    int version = kSceneFormatVersion; // as read; serializeScene always writes kSceneFormatVersion
    std::string name;
    // Parameter key -> value text in ParameterRegistry::set() form, in file order.
    std::vector<std::pair<std::string, std::string>> settings;
    CameraDescription camera;
    std::optional<QualityBudget> quality;
    std::vector<MaterialDescription> materials;
    std::vector<EntityDescription> entities;
    // Filled by parsing (unknown keys and the like); never written.
    std::vector<std::string> warnings;
};

// The entity's rotation as a unit quaternion (identity when `rotation` has no length).
inline glm::quat entityRotation(const EntityDescription& e) {
    if (e.rotationDegrees) return glm::quat(glm::radians(*e.rotationDegrees));
    const float length = glm::length(e.rotation);
    // Unit to float precision already: kept bit for bit, so that a saved rotation loads unchanged.
    if (std::abs(length - 1.0f) <= 4.0f * 1.1920929e-7f) return e.rotation;
    return length > 0.0f ? e.rotation / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

} // namespace penumbra
