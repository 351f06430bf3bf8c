// SPDX-License-Identifier: MIT
#include "scene/SceneCapture.h"

#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace penumbra {
namespace {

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
            walk.push_back(e);
            mMembers.insert(e);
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
        for (Entity a = e; a && mMembers.contains(a) && !mIndex.contains(a); a = mScene.parent(a)) chain.push_back(a);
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

} // namespace

SceneDescription describeScene(const LoadedScene& loaded, const HierarchyContext& scene,
                               const CameraDescription& camera,
                               std::vector<std::pair<std::string, std::string>> settings) {
    SceneDescription out;
    out.name = loaded.name;
    out.quality = loaded.quality;
    out.settings = std::move(settings);
    out.camera = camera;
    const EntityOrder order(loaded, scene);

    // Material indices: loaded.materials order first, then first use.
    std::unordered_map<MaterialHandle, const SceneMaterial*> used;
    std::vector<MaterialHandle> firstUse;
    for (Entity e : order.entities()) {
        const Render* r = scene.get<Render>(e);
        const SceneMaterial* m = scene.get<SceneMaterial>(e);
        if (r && m && scene.has<ScenePrimitive>(e) && used.emplace(r->material, m).second)
            firstUse.push_back(r->material);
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
        d.parent = order.indexOf(scene.parent(e));
        if (const Transform* t = scene.get<Transform>(e)) {
            d.position = t->position;
            d.rotation = t->rotation;
            d.scale = t->scale;
            const SceneRotationDegrees* degrees = scene.get<SceneRotationDegrees>(e);
            if (degrees && degrees->rotation == t->rotation) d.rotationDegrees = degrees->degrees;
        }
        if (const SceneModel* model = scene.get<SceneModel>(e)) d.model = model->path;
        if (const Render* r = scene.get<Render>(e)) {
            d.castShadows = r->castShadows;
            if (const ScenePrimitive* p = scene.get<ScenePrimitive>(e)) {
                d.primitive = p->desc;
                if (const auto it = materialIndex.find(r->material); it != materialIndex.end()) d.material = it->second;
            } else if (d.model.empty()) {
                out.warnings.push_back("entity '" + d.name +
                                       "': its mesh was not made from a primitive and is not saved");
            }
        }
        out.entities.push_back(std::move(d));
    }
    return out;
}

} // namespace penumbra
