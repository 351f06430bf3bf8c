// SPDX-License-Identifier: MIT
#include "app/EditorCommands.h"

#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace penumbra {
namespace {

constexpr std::array<const char*, 5> kShapeNames{"Empty", "Cube", "Sphere", "Plane", "Quad"};

PrimitiveDescription shapePrimitive(EditorShape shape) {
    PrimitiveDescription p;
    switch (shape) {
    case EditorShape::Sphere: p.kind = PrimitiveKind::Sphere; break;
    case EditorShape::Plane:
        p.kind = PrimitiveKind::Plane;
        p.sizeX = p.sizeZ = 4.0f;
        break;
    case EditorShape::Quad: p.kind = PrimitiveKind::Quad; break;
    case EditorShape::Empty:
    case EditorShape::Cube: p.kind = PrimitiveKind::Cube; break;
    }
    return p;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Scene files accept only positive scales.
bool validScale(glm::vec3 s) { return finite(s) && s.x > 0.0f && s.y > 0.0f && s.z > 0.0f; }

template <class T>
void copyComponent(HierarchyContext& h, Entity from, Entity to) {
    if (const T* c = h.get<T>(from)) {
        T copy = *c; // add() may reallocate the pool c points into
        h.add(to, std::move(copy));
    }
}

} // namespace

bool EditorCommands::refuse(const std::string& why) {
    mState.status = why;
    mLog.warn("editor", why);
    return false;
}

bool EditorCommands::editable(Entity e, const char* what) {
    if (!mScene.hierarchy.isAlive(e)) return refuse(std::string(what) + ": no entity selected");
    return true;
}

void EditorCommands::select(Entity e) { mState.selected = mScene.hierarchy.isAlive(e) ? e : Entity{}; }

Entity EditorCommands::find(std::string_view name) const {
    const HierarchyContext& h = mScene.hierarchy;
    std::vector<Entity> stack = h.roots();
    std::reverse(stack.begin(), stack.end());
    while (!stack.empty()) {
        const Entity e = stack.back();
        stack.pop_back();
        if (h.name(e) == name) return e;
        const auto children = h.children(e);
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
    return {};
}

bool EditorCommands::modelNode(Entity e) const {
    const HierarchyContext& h = mScene.hierarchy;
    if (!h.has<SceneModelNode>(e)) return false;
    // A node of a model opened as the scene itself (--scene FILE.gltf) belongs to no `model` entry.
    for (Entity a = h.parent(e); a; a = h.parent(a))
        if (h.has<SceneModel>(a)) return true;
    return false;
}

bool EditorCommands::refuseModelNode(Entity e, const char* what) {
    if (!modelNode(e)) return false;
    refuse(std::string(what) + ": '" + std::string(mScene.hierarchy.name(e)) +
           "' is part of a model: only its transform, material, Render (visibility) and castShadows can change");
    return true;
}

bool EditorCommands::sceneOwned(Entity e) const { return e && (e == mScene.loaded.camera || e == mScene.loaded.sun); }

bool EditorCommands::rename(Entity e, const std::string& name) {
    if (!editable(e, "rename") || refuseModelNode(e, "rename")) return false;
    if (mScene.hierarchy.name(e) == name) return true;
    if (name.empty()) mScene.hierarchy.remove<Name>(e);
    else mScene.hierarchy.add(e, Name{name});
    markDirty();
    return true;
}

Result<Entity> EditorCommands::create(EditorShape shape, Entity parent) {
    if (parent && (!mScene.hierarchy.isAlive(parent) || sceneOwned(parent))) parent = {};
    // Nothing goes inside a model: a new entity under one of its nodes goes under the model's entity.
    while (parent && modelNode(parent)) parent = mScene.hierarchy.parent(parent);
    const std::string name = kShapeNames[size_t(shape)];
    const Entity e = mScene.hierarchy.createEntity(name);
    if (!e) return Error{"create: too many entities"};
    mScene.hierarchy.add(e, Transform{});
    if (shape != EditorShape::Empty) {
        if (Status s = addShape(e, shapePrimitive(shape), name); !s) {
            mScene.hierarchy.destroyEntity(e);
            mState.status = s.error().message;
            return s.error();
        }
    }
    if (parent) mScene.hierarchy.setParent(e, parent);
    mScene.loaded.entities.push_back(e);
    select(e);
    markDirty();
    return e;
}

bool EditorCommands::destroy(Entity e) {
    if (!editable(e, "delete")) return false;
    if (sceneOwned(e)) return refuse("delete: the scene's camera and sun cannot be deleted");
    if (refuseModelNode(e, "delete")) return false;
    // The subtree's meshes and materials stay until no undo step needs them.
    std::vector<Entity> stack{e};
    while (!stack.empty()) {
        const Entity at = stack.back();
        stack.pop_back();
        if (const Render* r = mScene.hierarchy.get<Render>(at)) {
            mState.retiredMeshes.push_back(r->mesh);
            mState.retiredMaterials.push_back(r->material);
        }
        for (Entity c : mScene.hierarchy.children(at)) stack.push_back(c);
    }
    for (Entity a = mState.selected; a; a = mScene.hierarchy.parent(a))
        if (a == e) mState.selected = {};
    mScene.hierarchy.destroyEntity(e);
    forgetDeadEntities();
    markDirty();
    return true;
}

void EditorCommands::forgetDeadEntities() {
    std::erase_if(mScene.loaded.entities, [&](Entity e) { return !mScene.hierarchy.isAlive(e); });
}

Entity EditorCommands::copySubtree(Entity source, Entity parent) {
    HierarchyContext& h = mScene.hierarchy;
    const Entity copy = h.createEntity(std::string(h.name(source)));
    if (!copy) return {};
    copyComponent<Transform>(h, source, copy);
    copyComponent<Render>(h, source, copy);
    copyComponent<Light>(h, source, copy);
    copyComponent<Camera>(h, source, copy);
    copyComponent<Tick>(h, source, copy);
    copyComponent<ScenePrimitive>(h, source, copy);
    copyComponent<SceneMaterial>(h, source, copy);
    copyComponent<SceneModel>(h, source, copy);
    copyComponent<SceneRotationDegrees>(h, source, copy);
    copyComponent<SceneModelNode>(h, source, copy);
    copyComponent<SceneModelPrimitive>(h, source, copy);
    if (parent) h.setParent(copy, parent);
    mScene.loaded.entities.push_back(copy);
    // The span is invalidated by createEntity(); copy the list first.
    const std::vector<Entity> children(h.children(source).begin(), h.children(source).end());
    for (Entity c : children) copySubtree(c, copy);
    return copy;
}

Result<Entity> EditorCommands::duplicate(Entity e) {
    if (!editable(e, "duplicate")) return Error{mState.status};
    if (refuseModelNode(e, "duplicate")) return Error{mState.status};
    if (sceneOwned(e)) {
        refuse("duplicate: the scene's camera and sun cannot be duplicated");
        return Error{mState.status};
    }
    const Entity copy = copySubtree(e, mScene.hierarchy.parent(e));
    if (!copy) {
        refuse("duplicate: too many entities");
        return Error{mState.status};
    }
    const std::string name(mScene.hierarchy.name(e));
    mScene.hierarchy.add(copy, Name{(name.empty() ? std::string("entity") : name) + " copy"});
    select(copy);
    markDirty();
    return copy;
}

glm::mat4 EditorCommands::worldOf(Entity e) const {
    for (Entity a = e; a; a = mScene.hierarchy.parent(a))
        if (const Transform* t = mScene.hierarchy.get<Transform>(a)) return t->world;
    return glm::mat4(1.0f);
}

bool EditorCommands::reparent(Entity child, Entity parent) {
    HierarchyContext& h = mScene.hierarchy;
    if (!editable(child, "re-parent")) return false;
    if (parent && !h.isAlive(parent)) return refuse("re-parent: the new parent does not exist");
    if (sceneOwned(child) || sceneOwned(parent))
        return refuse("re-parent: the scene's camera and sun take no part in the hierarchy");
    if (refuseModelNode(child, "re-parent") || refuseModelNode(parent, "re-parent")) return false;
    if (h.parent(child) == parent) return true;
    const glm::mat4 world = worldOf(child);
    if (!h.setParent(child, parent))
        return refuse("re-parent: '" + std::string(h.name(parent)) + "' is '" + std::string(h.name(child)) +
                      "' or one of its descendants");
    if (Transform* t = h.get<Transform>(child)) {
        // World matrices are from the last updateTransforms(); the entity stays where it was drawn.
        const glm::mat4 local = glm::inverse(parent ? worldOf(parent) : glm::mat4(1.0f)) * world;
        // TRS cannot hold the shear a rotated parent with non-uniform scale produces; that part is lost.
        glm::vec3 scale{glm::length(glm::vec3(local[0])), glm::length(glm::vec3(local[1])),
                        glm::length(glm::vec3(local[2]))};
        if (glm::determinant(glm::mat3(local)) < 0.0f) scale.x = -scale.x;
        if (validScale(scale) && finite(glm::vec3(local[3]))) {
            const glm::mat3 rotation{glm::vec3(local[0]) / scale.x, glm::vec3(local[1]) / scale.y,
                                     glm::vec3(local[2]) / scale.z};
            t->position = glm::vec3(local[3]);
            t->rotation = glm::normalize(glm::quat_cast(rotation));
            t->scale = scale;
        }
    }
    markDirty();
    return true;
}

bool EditorCommands::setPosition(Entity e, glm::vec3 position) {
    if (!editable(e, "position")) return false;
    Transform* t = mScene.hierarchy.get<Transform>(e);
    if (!t) return refuse("position: the entity has no Transform");
    if (!finite(position)) return refuse("position: not a finite number");
    t->position = position;
    markDirty();
    return true;
}

bool EditorCommands::setRotationDegrees(Entity e, glm::vec3 degrees) {
    if (!editable(e, "rotation")) return false;
    Transform* t = mScene.hierarchy.get<Transform>(e);
    if (!t) return refuse("rotation: the entity has no Transform");
    if (!finite(degrees)) return refuse("rotation: not a finite number");
    t->rotation = glm::quat(glm::radians(degrees));
    mScene.hierarchy.add(e, SceneRotationDegrees{.degrees = degrees, .rotation = t->rotation});
    markDirty();
    return true;
}

bool EditorCommands::setScale(Entity e, glm::vec3 scale) {
    if (!editable(e, "scale")) return false;
    Transform* t = mScene.hierarchy.get<Transform>(e);
    if (!t) return refuse("scale: the entity has no Transform");
    if (!validScale(scale)) return refuse("scale: every component must be a finite number above 0");
    t->scale = scale;
    markDirty();
    return true;
}

bool EditorCommands::setCastShadows(Entity e, bool castShadows) {
    if (!editable(e, "castShadows")) return false;
    Render* r = mScene.hierarchy.get<Render>(e);
    if (!r) return refuse("castShadows: the entity has no Render");
    r->castShadows = castShadows;
    markDirty();
    return true;
}

} // namespace penumbra
