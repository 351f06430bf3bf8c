// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ModelData.h"
#include "penumbra/core/ResourceHandles.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/render/Material.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace penumbra {

// ECS components that remember what a scene file said about an entity, so that the live
// hierarchy can be written back (scene/SceneCapture.h). The renderer never reads them.

// The primitive the entity's Render::mesh was built from.
struct ScenePrimitive {
    PrimitiveDescription desc;
};

// The description behind Render::material. Every entity whose Render::material is the same
// handle holds an equal SceneMaterial; `albedo` is the texture loaded for desc.albedoTexture and
// `albedoImage` its decoded texels (sRGB), kept for the CPU references.
struct SceneMaterial {
    MaterialDescription desc;
    TextureHandle albedo;
    std::shared_ptr<const Image8> albedoImage;
};

// The glTF model a scene file's `model` entry loaded under this entity: the path as the file
// wrote it (relative to the scene file's folder, or absolute) and as it was opened. Its nodes
// are the entity's SceneModelNode descendants.
struct SceneModel {
    std::string path;
    std::string resolved;
};

// An entity made from a model's node (instantiateModelNodes): glTF node `node`, or with
// primitive >= 0 the child made for that primitive of the node's mesh; the local transform the
// model gives it, and the Render it was built with (`hasRender`), so that edits can be told
// apart from the model and a hidden mesh can be shown again.
struct SceneModelNode {
    uint32_t node = 0;
    int primitive = -1;
    std::string name;
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool hasRender = false;
    MeshHandle mesh;
    MaterialHandle material;
};

// The glTF primitive behind an entity's Render::mesh and Render::material (instantiateModel):
// the decoded model itself, shared, so the CPU references read the very vertices and texture
// images the GPU was given; meshes[mesh].primitives[primitive]; whether the GPU mesh was rewound
// for a mirroring world transform.
struct SceneModelPrimitive {
    std::shared_ptr<const Model> model;
    uint32_t mesh = 0;
    uint32_t primitive = 0;
    bool mirrored = false;
};

// A built-in demo scene's drawn entity (SceneBuilder): the mesh and material exactly as the GPU
// got them, shared between the entities that draw them, so the CPU references can trace it.
struct SceneBuiltPrimitive {
    std::shared_ptr<const MeshData> mesh;
    std::shared_ptr<const MaterialDesc> material;
};

// Euler XYZ degrees as the user wrote them; valid only while Transform::rotation equals
// `rotation` exactly, so an edit by anything else makes the quaternion authoritative again.
struct SceneRotationDegrees {
    glm::vec3 degrees{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

// The GPU material description for a scene material.
MaterialDesc gpuMaterialDesc(const MaterialDescription& material, TextureHandle albedo);

} // namespace penumbra
