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
// handle holds an equal SceneMaterial; `albedo` is the texture loaded for desc.albedoTexture.
struct SceneMaterial {
    MaterialDescription desc;
    TextureHandle albedo;
};

// The glTF model path the entity names (loaded or not).
struct SceneModel {
    std::string path;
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
