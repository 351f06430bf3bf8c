// SPDX-License-Identifier: MIT
#include "scene/SceneCapture.h"

#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace penumbra {
namespace {

// The entity with a SceneModel whose model made `e`, or null when `e` is not a model's node.
Entity modelOwner(const HierarchyContext& h, Entity e) {
    if (!h.has<SceneModelNode>(e)) return {};
    for (Entity a = h.parent(e); a; a = h.parent(a)) {
        if (h.has<SceneModel>(a)) return a;
        if (!h.has<SceneModelNode>(a)) return {};
    }
    return {};
}

// The parent a saved entity is written under: model nodes stand for their model's entity.
Entity savedParent(const HierarchyContext& h, Entity e) {
    const Entity p = h.parent(e);
    const Entity owner = modelOwner(h, p);
    return owner ? owner : p;
}

std::string savedModelPath(const SceneModel& m, const std::string& saveDir) {
    namespace fs = std::filesystem;
    if (saveDir.empty() || m.resolved.empty()) return m.path;
    std::error_code ec;
    const fs::path resolved = fs::absolute(m.resolved, ec).lexically_normal();
    const fs::path dir = fs::absolute(saveDir, ec).lexically_normal();
    if (ec) return m.path;
    if (!fs::path(m.path).is_absolute() && (dir / m.path).lexically_normal() == resolved) return m.path;
    // Inside the folder saved to: relative, so that the folder can move with its models.
    const fs::path relative = resolved.lexically_relative(dir);
    if (!relative.empty() && *relative.begin() != "..") return relative.string();
    return resolved.string();
}

// Entities to write and the order to write them in (every parent before its children).
class EntityOrder {
public:
    EntityOrder(const LoadedScene& loaded, const HierarchyContext& scene) : mScene(scene) {
        std::vector<Entity> walk;
        std::vector<Entity> stack;
        for (Entity root : scene.roots()) stack.push_back(root);
        std::reverse(stack.begin(), stack.end());
        while (!stack.empty()) {
            const Entity e = stack.back();
            stack.pop_back();
            if (e == loaded.camera || e == loaded.sun) continue;
            if (!modelOwner(scene, e)) {
                walk.push_back(e);
                mMembers.insert(e);
            }
            const auto children = scene.children(e);
            for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
        }
        for (Entity e : loaded.entities) list(e);
        for (Entity e : walk) list(e);
    }

    const std::vector<Entity>& entities() const { return mOrder; }
    // Index in entities(), or -1 for the null entity.
    int indexOf(Entity e) const {
        const auto it = mIndex.find(e);
        return it == mIndex.end() ? -1 : it->second;
    }

private:
    void list(Entity e) {
        if (!mMembers.contains(e) || mIndex.contains(e)) return;
        std::vector<Entity> chain; // e and its unlisted ancestors, innermost first
        for (Entity a = e; a && mMembers.contains(a) && !mIndex.contains(a); a = savedParent(mScene, a))
            chain.push_back(a);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            mIndex.emplace(*it, int(mOrder.size()));
            mOrder.push_back(*it);
        }
    }

    const HierarchyContext& mScene;
    std::unordered_set<Entity> mMembers;
    std::unordered_map<Entity, int> mIndex;
    std::vector<Entity> mOrder;
};

// The model nodes under a model's entity, in pre-order.
std::vector<Entity> modelNodes(const HierarchyContext& h, Entity root) {
    std::vector<Entity> out, stack;
    const auto push = [&](Entity parent) {
        const auto kids = h.children(parent);
        for (auto it = kids.rbegin(); it != kids.rend(); ++it)
            if (h.has<SceneModelNode>(*it)) stack.push_back(*it);
    };
    push(root);
    while (!stack.empty()) {
        const Entity e = stack.back();
        stack.pop_back();
        out.push_back(e);
        push(e);
    }
    return out;
}

// What differs on a model node from what its model made; nothing when nothing does.
std::optional<ModelNodeOverride> describeOverride(const HierarchyContext& h, Entity e,
                                                  const std::unordered_map<MaterialHandle, int>& materialIndex) {
    const SceneModelNode& node = *h.get<SceneModelNode>(e);
    ModelNodeOverride o{.node = node.node, .primitive = node.primitive, .nodeName = node.name};
    bool changed = false;
    if (const Transform* t = h.get<Transform>(e);
        t && (t->position != node.position || t->rotation != node.rotation || t->scale != node.scale)) {
        o.transform = changed = true;
        o.position = t->position;
        o.rotation = t->rotation;
        o.scale = t->scale;
        const SceneRotationDegrees* degrees = h.get<SceneRotationDegrees>(e);
        if (degrees && degrees->rotation == t->rotation) o.rotationDegrees = degrees->degrees;
    }
    const Render* r = h.get<Render>(e);
    if (node.hasRender && !r) o.visible = false, changed = true;
    if (r && h.has<SceneMaterial>(e)) {
        if (const auto it = materialIndex.find(r->material); it != materialIndex.end()) o.material = it->second, changed = true;
    }
    if (r && !r->castShadows) o.castShadows = false, changed = true;
    if (!changed) return std::nullopt;
    return o;
}

} // namespace

SceneDescription describeScene(const LoadedScene& loaded, const HierarchyContext& scene,
                               const CameraDescription& camera,
                               std::vector<std::pair<std::string, std::string>> settings, const std::string& saveDir) {
    SceneDescription out;
    out.name = loaded.name;
    out.quality = loaded.quality;
    out.settings = std::move(settings);
    out.camera = camera;
    const EntityOrder order(loaded, scene);

    // Material indices: loaded.materials order first, then first use.
    std::unordered_map<MaterialHandle, const SceneMaterial*> used;
    std::vector<MaterialHandle> firstUse;
    const auto use = [&](Entity e, bool modelNode) {
        const Render* r = scene.get<Render>(e);
        const SceneMaterial* m = scene.get<SceneMaterial>(e);
        if (r && m && (modelNode || scene.has<ScenePrimitive>(e)) && used.emplace(r->material, m).second)
            firstUse.push_back(r->material);
    };
    for (Entity e : order.entities()) {
        use(e, false);
        if (scene.has<SceneModel>(e))
            for (Entity n : modelNodes(scene, e)) use(n, true);
    }
    std::unordered_map<MaterialHandle, int> materialIndex;
    const auto addMaterial = [&](MaterialHandle h) {
        const auto it = used.find(h);
        if (it == used.end() || materialIndex.contains(h)) return;
        materialIndex.emplace(h, int(out.materials.size()));
        out.materials.push_back(it->second->desc);
    };
    for (MaterialHandle h : loaded.materials) addMaterial(h);
    for (MaterialHandle h : firstUse) addMaterial(h);

    for (Entity e : order.entities()) {
        EntityDescription d;
        d.name = std::string(scene.name(e));
        d.parent = order.indexOf(savedParent(scene, e));
        if (const Transform* t = scene.get<Transform>(e)) {
            d.position = t->position;
            d.rotation = t->rotation;
            d.scale = t->scale;
            const SceneRotationDegrees* degrees = scene.get<SceneRotationDegrees>(e);
            if (degrees && degrees->rotation == t->rotation) d.rotationDegrees = degrees->degrees;
        } else {
            d.hasTransform = false;
        }
        if (const SceneModel* model = scene.get<SceneModel>(e)) {
            d.model = savedModelPath(*model, saveDir);
            for (Entity n : modelNodes(scene, e)) {
                std::optional<ModelNodeOverride> o = describeOverride(scene, n, materialIndex);
                if (o) d.overrides.push_back(std::move(*o));
            }
        }
        if (const Light* l = scene.get<Light>(e))
            d.light = LightDescription{.type = LightKind(int(l->type)), .color = l->color, .intensity = l->intensity,
                                       .range = l->range, .innerConeRadians = l->innerConeRad,
                                       .outerConeRadians = l->outerConeRad};
        if (const Camera* c = scene.get<Camera>(e))
            d.camera = CameraComponentDescription{.verticalFovRadians = c->verticalFovRad, .nearPlane = c->nearPlane,
                                                  .farPlane = c->farPlane};
        if (const Render* r = scene.get<Render>(e)) {
            d.castShadows = r->castShadows;
            if (const ScenePrimitive* p = scene.get<ScenePrimitive>(e)) {
                d.primitive = p->desc;
                if (const auto it = materialIndex.find(r->material); it != materialIndex.end()) d.material = it->second;
            } else if (!scene.has<SceneModel>(e)) {
                out.warnings.push_back("entity '" + d.name +
                                       "': its mesh was not made from a primitive and is not saved");
            }
        }
        out.entities.push_back(std::move(d));
    }
    return out;
}

} // namespace penumbra
