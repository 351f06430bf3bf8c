// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/HierarchyContext.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace penumbra {

enum class EditorShape : uint8_t { Empty, Cube, Sphere, Plane, Quad };
enum class EditorComponent : uint8_t { Transform, Render, Light, Camera };

// Every change the editor makes to a scene, for the widgets and for EditorScript alike. Each
// successful change to something a scene file stores (names, the hierarchy, transforms,
// primitives, materials, castShadows) sets state.dirty. Entities the editor creates go into
// loaded.entities, meshes into loaded.meshes and materials into loaded.materials, so that
// releaseScene() frees them. Failures change nothing, return false or an Error and leave the
// reason in state.status.
class EditorCommands {
public:
    EditorCommands(EditorScene& scene, EditorState& state, Log& log) : mScene(scene), mState(state), mLog(log) {}

    // The null entity or a live one.
    void select(Entity e);
    // The first entity named `name` in hierarchy pre-order, or null.
    Entity find(std::string_view name) const;
    // The loaded scene's camera and sun: the loader makes them, so they are not saved and cannot
    // be deleted, duplicated, re-parented or given children.
    bool sceneOwned(Entity e) const;

    bool rename(Entity e, const std::string& name);
    // A new entity named after the shape (with a primitive mesh and its own material unless
    // Empty), under `parent` (null: a root), selected.
    Result<Entity> create(EditorShape shape, Entity parent);
    // Destroys e and its descendants.
    bool destroy(Entity e);
    // Copies e and its descendants with every component (sharing meshes and materials) next to
    // e under the same parent; the copy is named "<name> copy" and selected.
    Result<Entity> duplicate(Entity e);
    // Makes child a child of parent (null: a root), keeping its world transform. Refuses cycles.
    bool reparent(Entity child, Entity parent);

    bool setPosition(Entity e, glm::vec3 position);
    // Euler XYZ degrees (SceneDescription's convention); remembered for saving as written.
    bool setRotationDegrees(Entity e, glm::vec3 degrees);
    bool setScale(Entity e, glm::vec3 scale);
    bool setCastShadows(Entity e, bool castShadows);

    // A new GPU material from `material` replaces e's material for every entity that shares it;
    // the old one is destroyed.
    Status setMaterial(Entity e, const MaterialDescription& material);
    // Gives e a material of its own: a copy of its current description (or the default one).
    Status separateMaterial(Entity e);
    // Number of entities whose Render uses e's material.
    size_t materialUsers(Entity e) const;
    // A new mesh for e alone; the old one is destroyed when nothing else uses it.
    Status setPrimitive(Entity e, const PrimitiveDescription& primitive);

    // Render comes with a unit cube and a new material (on a model's node: the mesh and material
    // the model gave it); Light as a point light.
    Status addComponent(Entity e, EditorComponent component);
    bool removeComponent(Entity e, EditorComponent component);
    // Light and Camera fields; refused when out of what a scene file accepts.
    bool setLight(Entity e, const Light& light);
    bool setCamera(Entity e, const Camera& camera);

    // Loads the glTF at `path` (loadGltf) under a new entity named after the file, below `parent`
    // (null: a root), and selects it. Saved as a `model` entry; its nodes are part of the model:
    // only their transform, material, visibility (the Render component) and castShadows are
    // edited, and they cannot be renamed, deleted, duplicated, re-parented or given children.
    Result<Entity> addModel(const std::string& path, Entity parent);
    // Whether e is a node made by a `model` entry (a SceneModelNode under a SceneModel).
    bool modelNode(Entity e) const;

    void markDirty() {
        mState.dirty = true;
        mState.pendingEdit = true;
    }
    EditorScene& scene() { return mScene; }
    const EditorScene& scene() const { return mScene; }
    EditorState& state() { return mState; }

private:
    bool refuse(const std::string& why);
    bool editable(Entity e, const char* what);
    Result<MaterialHandle> newMaterial(const MaterialDescription& material, TextureHandle albedo);
    Result<MeshHandle> newMesh(const PrimitiveDescription& primitive);
    Status addShape(Entity e, const PrimitiveDescription& primitive, const std::string& materialName);
    void releaseMeshIfUnused(MeshHandle mesh);
    bool refuseModelNode(Entity e, const char* what);
    Entity copySubtree(Entity source, Entity parent);
    glm::mat4 worldOf(Entity e) const;
    void forgetDeadEntities();

    EditorScene& mScene;
    EditorState& mState;
    Log& mLog;
};

} // namespace penumbra
