// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "penumbra/core/MeshData.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace penumbra {

// A decoded texture image. srgb: sampled as sRGB (base colour, emissive) or linear (data maps).
struct ModelTexture {
    std::string name;
    Image8 image;
    bool srgb = true;
};

enum class AlphaMode { Opaque, Mask, Blend };

// Metallic-roughness material; texture fields index Model::textures, -1 = none.
struct ModelMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    int baseColorTexture = -1;
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    int metallicRoughnessTexture = -1;
    int normalTexture = -1;
    float normalScale = 1.0f;
    glm::vec3 emissiveFactor{0.0f};
    int emissiveTexture = -1;
    int occlusionTexture = -1; // R channel (often the metal-roughness texture's)
    float occlusionStrength = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

// One triangle list; material indexes Model::materials, -1 = default material.
struct ModelPrimitive {
    MeshData mesh;
    int material = -1;
};

struct ModelMesh {
    std::string name;
    std::vector<ModelPrimitive> primitives;
};

// Local transform relative to the parent (right-handed, +Y up). parent indexes Model::nodes and
// is always smaller than this node's own index; mesh indexes Model::meshes, -1 = none.
struct ModelNode {
    std::string name;
    int parent = -1;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    int mesh = -1;
};

// CPU description of a loaded model; all vertex data is finite and every index is in range.
struct Model {
    std::vector<ModelNode> nodes; // the displayed scene's nodes, parents before children
    std::vector<ModelMesh> meshes;
    std::vector<ModelMaterial> materials;
    std::vector<ModelTexture> textures;
    glm::vec3 boundsMin{0.0f}; // world space over `nodes`; both zero when nothing has geometry
    glm::vec3 boundsMax{0.0f};
    std::vector<std::string> warnings; // non-fatal problems, each naming the file and the object
};

} // namespace penumbra
