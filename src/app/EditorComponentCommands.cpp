// SPDX-License-Identifier: MIT
// EditorCommands: the changes that create or destroy GPU meshes and materials.
#include "app/EditorCommands.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "assets/GltfLoader.h"
#include "scene/ModelNodes.h"
#include "scene/PrimitiveMesh.h"
#include "scene/SceneComponents.h"
#include "scene/SceneEntityParser.h"
#include "scene/SceneNames.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace penumbra {
namespace {

bool within(float v, float lo, float hi) { return v >= lo && v <= hi; } // false for NaN

// What makes a description unsavable (the scene parser's ranges), or empty.
std::string materialProblem(const MaterialDescription& m) {
    for (int i = 0; i < 3; ++i)
        if (!within(m.baseColor[i], 0.0f, 1.0e4f)) return "baseColor components must be in [0, 10000]";
    if (!within(m.opacity, 0.0f, 1.0f)) return "opacity must be in [0, 1]";
    if (!within(m.metallic, 0.0f, 1.0f)) return "metallic must be in [0, 1]";
    if (!within(m.roughness, 0.0f, 1.0f)) return "roughness must be in [0, 1]";
    if (!within(m.occlusion, 0.0f, 1.0f)) return "occlusion must be in [0, 1]";
    if (!within(m.specular, 0.0f, 100.0f)) return "specular must be in [0, 100]";
    if (!within(m.shininess, 1.0f, 4096.0f)) return "shininess must be in [1, 4096]";
    if (!within(m.emissive, 0.0f, 1.0e4f)) return "emissive must be in [0, 10000]";
    return {};
}

std::string primitiveProblem(const PrimitiveDescription& p) {
    const float maxSize = float(kMaxPrimitiveSize);
    const auto size = [&](float v) { return v > 0.0f && v <= maxSize; };
    switch (p.kind) {
    case PrimitiveKind::Cube: return size(p.size) ? "" : "size must be in (0, 10^6]";
    case PrimitiveKind::Sphere:
        if (!size(p.radius)) return "radius must be in (0, 10^6]";
        if (p.segments < 3 || p.segments > kMaxSphereSegments || p.rings < 2 || p.rings > kMaxSphereRings)
            return "segments must be in [3, 1024] and rings in [2, 1024]";
        return {};
    case PrimitiveKind::Plane:
        if (!size(p.sizeX) || !size(p.sizeZ)) return "sizes must be in (0, 10^6]";
        return p.subdivisions >= 1 && p.subdivisions <= kMaxPlaneSubdivisions ? ""
                                                                              : "subdivisions must be in [1, 1024]";
    case PrimitiveKind::Quad: return size(p.sizeX) && size(p.sizeY) ? "" : "sizes must be in (0, 10^6]";
    case PrimitiveKind::Heightmap:
        if (!size(p.sizeX) || !size(p.sizeZ)) return "sizes must be in (0, 10^6]";
        if (p.cellsX < 1 || p.cellsX > kMaxHeightmapCells || p.cellsZ < 1 || p.cellsZ > kMaxHeightmapCells)
            return "cells must be in [1, 2048]";
        return std::isfinite(p.heightScale) ? "" : "heightScale must be finite";
    }
    return {};
}

} // namespace

Result<MaterialHandle> EditorCommands::newMaterial(const MaterialDescription& material, TextureHandle albedo) {
    auto handle = mScene.render.createMaterial(gpuMaterialDesc(material, albedo));
    if (!handle) {
        mState.status = "material '" + material.name + "': " + handle.error().message;
        return Error{mState.status};
    }
    return handle;
}

Result<MeshHandle> EditorCommands::newMesh(const PrimitiveDescription& primitive) {
    auto mesh = mScene.render.createMesh(buildPrimitiveMesh(primitive),
                                         std::string(kPrimitiveKindNames[size_t(primitive.kind)]));
    if (!mesh) {
        mState.status = "mesh: " + mesh.error().message;
        return Error{mState.status};
    }
    mScene.loaded.meshes.push_back(*mesh);
    return mesh;
}

Status EditorCommands::addShape(Entity e, const PrimitiveDescription& primitive, const std::string& materialName) {
    auto mesh = newMesh(primitive);
    if (!mesh) return mesh.error();
    const MaterialDescription material{.name = materialName};
    auto handle = newMaterial(material, {});
    if (!handle) {
        releaseMeshIfUnused(*mesh);
        return handle.error();
    }
    mScene.loaded.materials.push_back(*handle);
    mScene.hierarchy.add(e, Render{.mesh = *mesh, .material = *handle});
    mScene.hierarchy.add(e, ScenePrimitive{.desc = primitive});
    mScene.hierarchy.add(e, SceneMaterial{.desc = material});
    return {};
}

// Undo may bring the mesh back: it is destroyed by EditorHistory once no step needs it (and with
// the scene otherwise).
void EditorCommands::releaseMeshIfUnused(MeshHandle mesh) { mState.retiredMeshes.push_back(mesh); }

size_t EditorCommands::materialUsers(Entity e) const {
    const Render* own = mScene.hierarchy.get<Render>(e);
    if (!own) return 0;
    const MaterialHandle material = own->material;
    size_t users = 0;
    mScene.hierarchy.each<Render>([&](Entity, Render& r) { users += r.material == material ? 1 : 0; });
    return users;
}

Status EditorCommands::setMaterial(Entity e, const MaterialDescription& material) {
    if (!editable(e, "material")) return Error{mState.status};
    const Render* own = mScene.hierarchy.get<Render>(e);
    if (!own) {
        refuse("material: the entity has no Render");
        return Error{mState.status};
    }
    if (const std::string problem = materialProblem(material); !problem.empty()) {
        refuse("material: " + problem);
        return Error{mState.status};
    }
    const MaterialHandle old = own->material;
    const SceneMaterial* current = mScene.hierarchy.get<SceneMaterial>(e);
    // A changed texture path is not loaded here; the texture stays the one already loaded.
    const TextureHandle albedo = current ? current->albedo : TextureHandle{};
    const std::shared_ptr<const Image8> albedoImage = current ? current->albedoImage : nullptr;
    auto handle = newMaterial(material, albedo);
    if (!handle) return handle.error();
    std::vector<Entity> users;
    mScene.hierarchy.each<Render>([&](Entity user, Render& r) {
        if (r.material != old) return;
        r.material = *handle;
        users.push_back(user);
    });
    for (Entity user : users)
        mScene.hierarchy.add(user, SceneMaterial{.desc = material, .albedo = albedo, .albedoImage = albedoImage});
    // The new material takes the old one's place, so saving keeps the material order.
    // The old one stays (released with the scene) until no undo step needs it.
    auto& materials = mScene.loaded.materials;
    if (const auto it = std::find(materials.begin(), materials.end(), old); it != materials.end()) {
        *it = *handle;
        materials.push_back(old);
    } else {
        materials.push_back(*handle);
    }
    mState.retiredMaterials.push_back(old);
    markDirty();
    return {};
}

Status EditorCommands::separateMaterial(Entity e) {
    if (!editable(e, "material")) return Error{mState.status};
    Render* own = mScene.hierarchy.get<Render>(e);
    if (!own) {
        refuse("material: the entity has no Render");
        return Error{mState.status};
    }
    const SceneMaterial* current = mScene.hierarchy.get<SceneMaterial>(e);
    const SceneMaterial copy = current ? *current : SceneMaterial{.desc = MaterialDescription{.name = "default"}};
    auto handle = newMaterial(copy.desc, copy.albedo);
    if (!handle) return handle.error();
    mScene.loaded.materials.push_back(*handle);
    mScene.hierarchy.get<Render>(e)->material = *handle;
    mScene.hierarchy.add(e, copy);
    markDirty();
    return {};
}

Status EditorCommands::setPrimitive(Entity e, const PrimitiveDescription& primitive) {
    if (!editable(e, "primitive")) return Error{mState.status};
    if (refuseModelNode(e, "primitive")) return Error{mState.status};
    if (!mScene.hierarchy.has<Render>(e)) {
        refuse("primitive: the entity has no Render");
        return Error{mState.status};
    }
    if (const std::string problem = primitiveProblem(primitive); !problem.empty()) {
        refuse("primitive: " + problem);
        return Error{mState.status};
    }
    auto mesh = newMesh(primitive);
    if (!mesh) return mesh.error();
    Render* r = mScene.hierarchy.get<Render>(e);
    const MeshHandle old = r->mesh;
    r->mesh = *mesh;
    mScene.hierarchy.add(e, ScenePrimitive{.desc = primitive});
    releaseMeshIfUnused(old);
    markDirty();
    return {};
}

Status EditorCommands::addComponent(Entity e, EditorComponent component) {
    if (!editable(e, "add component")) return Error{mState.status};
    HierarchyContext& h = mScene.hierarchy;
    if (const SceneModelNode* node = h.get<SceneModelNode>(e); node && modelNode(e)) {
        if (component != EditorComponent::Render || !node->hasRender) {
            refuseModelNode(e, "add component");
            return Error{mState.status};
        }
        if (!h.has<Render>(e)) {
            const Render shown{.mesh = node->mesh, .material = node->material};
            h.add(e, shown);
            markDirty();
        }
        return {};
    }
    switch (component) {
    case EditorComponent::Transform:
        if (!h.has<Transform>(e)) h.add(e, Transform{});
        break;
    case EditorComponent::Render:
        if (h.has<Render>(e)) break;
        if (Status s = addShape(e, PrimitiveDescription{}, std::string(h.name(e))); !s) return s;
        break;
    case EditorComponent::Light:
        if (!h.has<Light>(e)) h.add(e, Light{.type = LightType::Point});
        break;
    case EditorComponent::Camera:
        if (!h.has<Camera>(e)) h.add(e, Camera{});
        break;
    }
    markDirty();
    return {};
}

bool EditorCommands::removeComponent(Entity e, EditorComponent component) {
    if (!editable(e, "remove component")) return false;
    if (sceneOwned(e)) return refuse("remove component: the scene's camera and sun keep theirs");
    HierarchyContext& h = mScene.hierarchy;
    if (modelNode(e) && component != EditorComponent::Render) return !refuseModelNode(e, "remove component");
    switch (component) {
    case EditorComponent::Transform:
        h.remove<Transform>(e);
        h.remove<SceneRotationDegrees>(e);
        break;
    case EditorComponent::Render:
        if (const Render* r = h.get<Render>(e)) {
            const MeshHandle mesh = r->mesh;
            const MaterialHandle material = r->material;
            h.remove<Render>(e);
            h.remove<ScenePrimitive>(e);
            h.remove<SceneMaterial>(e);
            releaseMeshIfUnused(mesh);
            mState.retiredMaterials.push_back(material);
        }
        break;
    case EditorComponent::Light: h.remove<Light>(e); break;
    case EditorComponent::Camera: h.remove<Camera>(e); break;
    }
    markDirty();
    return true;
}

namespace {

bool finiteIn(float v, float lo, float hi) { return v >= lo && v <= hi; }

} // namespace

bool EditorCommands::setLight(Entity e, const Light& light) {
    if (!editable(e, "light")) return false;
    Light* l = mScene.hierarchy.get<Light>(e);
    if (!l) return refuse("light: the entity has no Light");
    const float most = float(kMaxLightValue);
    for (int i = 0; i < 3; ++i)
        if (!finiteIn(light.color[i], 0.0f, most)) return refuse("light: colour components must be in [0, 10^6]");
    if (!finiteIn(light.intensity, 0.0f, most) || !finiteIn(light.range, 0.0f, most))
        return refuse("light: intensity and range must be in [0, 10^6]");
    const float cone = float(kMaxConeRadians);
    if (!finiteIn(light.innerConeRad, 0.0f, cone) || !finiteIn(light.outerConeRad, 0.0f, cone))
        return refuse("light: cone angles must be in [0, 90] degrees");
    *l = light;
    if (!sceneOwned(e)) markDirty(); // the sun follows sun.* and is not saved
    return true;
}

bool EditorCommands::setCamera(Entity e, const Camera& camera) {
    if (!editable(e, "camera")) return false;
    Camera* c = mScene.hierarchy.get<Camera>(e);
    if (!c) return refuse("camera: the entity has no Camera");
    if (!(camera.verticalFovRad > 0.0f && camera.verticalFovRad < 3.14159f))
        return refuse("camera: the field of view must be in (0, 180) degrees");
    if (!finiteIn(camera.nearPlane, 1.0e-6f, 1.0e6f) || !finiteIn(camera.farPlane, 0.0f, 1.0e7f) ||
        !(camera.farPlane > camera.nearPlane))
        return refuse("camera: near must be in (0, 10^6] and far beyond it, at most 10^7");
    *c = camera;
    if (!sceneOwned(e)) markDirty(); // the scene's camera follows the controller and camera.fov
    return true;
}

Result<Entity> EditorCommands::addModel(const std::string& path, Entity parent) {
    if (parent && (!mScene.hierarchy.isAlive(parent) || sceneOwned(parent))) parent = {};
    while (parent && modelNode(parent)) parent = mScene.hierarchy.parent(parent);
    auto model = loadGltf(path);
    if (!model) {
        refuse("add model: " + model.error().message);
        return Error{mState.status};
    }
    for (const std::string& w : model->warnings) mLog.warn("scene", w);
    HierarchyContext& h = mScene.hierarchy;
    const Entity e = h.createEntity(std::filesystem::path(path).stem().string());
    if (!e) {
        refuse("add model: too many entities");
        return Error{mState.status};
    }
    h.add(e, Transform{});
    std::error_code ec;
    const std::string resolved = std::filesystem::absolute(path, ec).lexically_normal().string();
    h.add(e, SceneModel{.path = path, .resolved = ec ? path : resolved});
    if (parent) h.setParent(e, parent);
    LoadedScene part;
    if (Status s = instantiateModelNodes(std::make_shared<const Model>(std::move(*model)), path, e, h,
                                         mScene.render, part);
        !s) {
        h.destroyEntity(e);
        refuse("add model: " + s.error().message);
        return Error{mState.status};
    }
    mScene.loaded.entities.push_back(e);
    mScene.loaded.entities.insert(mScene.loaded.entities.end(), part.entities.begin(), part.entities.end());
    mScene.loaded.meshes.insert(mScene.loaded.meshes.end(), part.meshes.begin(), part.meshes.end());
    mScene.loaded.materials.insert(mScene.loaded.materials.end(), part.materials.begin(), part.materials.end());
    mScene.loaded.textures.insert(mScene.loaded.textures.end(), part.textures.begin(), part.textures.end());
    select(e);
    markDirty();
    return e;
}

} // namespace penumbra
