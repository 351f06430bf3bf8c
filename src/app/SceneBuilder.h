// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"
#include "scene/SceneComponents.h"

#include <glm/gtc/quaternion.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace penumbra {

// Collects what a scene creates; any failure unwinds through releaseScene().
struct PbrTerms {
    float metallic = 0.0f;
    float roughness = 0.5f;
};

class SceneBuilder {
public:
    SceneBuilder(HierarchyContext& scene, RenderContext& render, LoadedScene& out)
        : mScene(scene), mRender(render), mOut(out) {}

    Result<MeshHandle> mesh(const MeshData& data, const std::string& name) {
        auto m = mRender.createMesh(data, name);
        if (m) {
            mOut.meshes.push_back(*m);
            mMeshes[m->bits] = std::make_shared<const MeshData>(data);
        }
        return m;
    }
    // Blinn-Phong's terms, and PBR's (metallic 0 and the roughness the shininess stands for
    // unless given).
    Result<MaterialHandle> material(const std::string& name, glm::vec3 color, float spec, float shininess,
                                    std::optional<PbrTerms> pbr = std::nullopt) {
        MaterialDesc d;
        d.name = name;
        d.baseColor = glm::vec4(color, 1.0f);
        d.specularStrength = spec;
        d.shininess = shininess;
        d.metallic = pbr ? pbr->metallic : 0.0f;
        d.roughness = pbr ? pbr->roughness : roughnessFromShininess(shininess);
        auto m = mRender.createMaterial(d);
        if (m) {
            mOut.materials.push_back(*m);
            mMaterials[m->bits] = std::make_shared<const MaterialDesc>(d);
        }
        return m;
    }
    Entity object(const std::string& name, MeshHandle mesh, MaterialHandle material, glm::vec3 position,
                  glm::vec3 scale = glm::vec3(1.0f), glm::quat rotation = glm::quat(1, 0, 0, 0)) {
        Entity e = mScene.createEntity(name);
        mScene.add(e, Transform{.position = position, .rotation = rotation, .scale = scale});
        mScene.add(e, Render{.mesh = mesh, .material = material});
        const auto m = mMeshes.find(mesh.bits);
        const auto d = mMaterials.find(material.bits);
        if (m != mMeshes.end() && d != mMaterials.end())
            mScene.add(e, SceneBuiltPrimitive{.mesh = m->second, .material = d->second});
        mOut.entities.push_back(e);
        return e;
    }

    HierarchyContext& scene() { return mScene; }

private:
    HierarchyContext& mScene;
    RenderContext& mRender;
    LoadedScene& mOut;
    // CPU copies of what this builder made, by handle value (for SceneBuiltPrimitive).
    std::map<uint32_t, std::shared_ptr<const MeshData>> mMeshes;
    std::map<uint32_t, std::shared_ptr<const MaterialDesc>> mMaterials;
};

// Returns the error of a failed Result from the enclosing function.
#define PENUMBRA_TRY(var, expr)                 \
    auto var = (expr);                          \
    if (!var) return var.error();

} // namespace penumbra
