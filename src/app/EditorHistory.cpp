// SPDX-License-Identifier: MIT
#include "app/EditorHistory.h"

#include "penumbra/render/RenderContext.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace penumbra {
namespace {

template <class T>
void put(HierarchyContext& h, Entity e, const std::optional<T>& value) {
    if (value) h.add(e, *value);
    else h.remove<T>(e);
}

template <class T>
std::optional<T> take(const HierarchyContext& h, Entity e) {
    const T* c = h.get<T>(e);
    return c ? std::optional<T>(*c) : std::nullopt;
}

} // namespace

void EditorHistory::clear() {
    mSteps.clear();
    mCurrent = 0;
    mSaved.reset();
    mSavedPending = false;
}

uint32_t EditorHistory::idOf(HierarchyContext& h, Entity e) {
    if (const EditorId* id = h.get<EditorId>(e)) return id->value;
    const uint32_t id = mNextId++;
    h.add(e, EditorId{id});
    return id;
}

size_t EditorHistory::bytes() const {
    size_t total = 0;
    for (const Snapshot& s : mSteps) total += s.bytes;
    return total;
}

EditorHistory::Snapshot EditorHistory::capture(EditorScene& scene, const ParameterRegistry& registry) {
    HierarchyContext& h = scene.hierarchy;
    Snapshot s;
    std::unordered_set<Entity> managed;
    for (Entity e : scene.loaded.entities)
        if (h.isAlive(e)) managed.insert(e);
    // Pre-order over the managed entities: parents before children, children in their order.
    std::vector<Entity> stack;
    for (Entity root : h.roots()) stack.push_back(root);
    std::reverse(stack.begin(), stack.end());
    while (!stack.empty()) {
        const Entity e = stack.back();
        stack.pop_back();
        if (managed.contains(e)) {
            EntityRecord r;
            r.id = idOf(h, e);
            const Entity parent = h.parent(e);
            r.parent = parent && managed.contains(parent) ? idOf(h, parent) : 0;
            r.name = std::string(h.name(e));
            r.transform = take<Transform>(h, e);
            r.render = take<Render>(h, e);
            r.light = take<Light>(h, e);
            r.camera = take<Camera>(h, e);
            r.tick = take<Tick>(h, e);
            r.primitive = take<ScenePrimitive>(h, e);
            r.material = take<SceneMaterial>(h, e);
            r.model = take<SceneModel>(h, e);
            r.modelNode = take<SceneModelNode>(h, e);
            r.modelPrimitive = take<SceneModelPrimitive>(h, e);
            r.degrees = take<SceneRotationDegrees>(h, e);
            s.bytes += sizeof(EntityRecord) + r.name.size() + (r.material ? r.material->desc.name.size() : 0) +
                       (r.model ? r.model->path.size() + r.model->resolved.size() : 0) +
                       (r.primitive ? r.primitive->desc.height.waves.size() * sizeof(HeightWave) : 0);
            s.entities.push_back(std::move(r));
        }
        const auto children = h.children(e);
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
    for (Entity e : scene.loaded.entities)
        if (h.isAlive(e)) s.loadedOrder.push_back(idOf(h, e));
    for (const Param& p : registry.params())
        if (auto v = registry.get(p.key)) s.settings.emplace_back(p.key, *v);
    s.bytes += s.loadedOrder.size() * sizeof(uint32_t);
    for (const auto& [k, v] : s.settings) s.bytes += k.size() + v.size() + 2 * sizeof(std::string);
    return s;
}

void EditorHistory::restore(const Snapshot& s, EditorScene& scene, EditorState& state, ParameterRegistry& registry) {
    HierarchyContext& h = scene.hierarchy;
    std::unordered_map<uint32_t, Entity> live;
    for (Entity e : scene.loaded.entities)
        if (h.isAlive(e)) {
            const EditorId* id = h.get<EditorId>(e);
            if (id) live.emplace(id->value, e);
        }
    std::unordered_set<uint32_t> wanted;
    for (const EntityRecord& r : s.entities) wanted.insert(r.id);
    // Detach what stays, so that destroying what goes takes nothing else with it.
    for (const auto& [id, e] : live)
        if (wanted.contains(id)) h.setParent(e, Entity{});
    std::vector<Entity> gone;
    for (Entity e : scene.loaded.entities) {
        const EditorId* id = h.isAlive(e) ? h.get<EditorId>(e) : nullptr;
        if (!h.isAlive(e) || (id && wanted.contains(id->value))) continue;
        gone.push_back(e);
        // Their meshes and materials stay while a step refers to them (redo), then collect() frees them.
        if (const Render* r = h.get<Render>(e)) {
            state.retiredMeshes.push_back(r->mesh);
            state.retiredMaterials.push_back(r->material);
        }
        if (const SceneModelNode* n = h.get<SceneModelNode>(e); n && n->hasRender) {
            state.retiredMeshes.push_back(n->mesh);
            state.retiredMaterials.push_back(n->material);
        }
    }
    for (Entity e : gone) h.destroyEntity(e);
    std::unordered_map<uint32_t, Entity> byId;
    for (const EntityRecord& r : s.entities) {
        Entity e;
        if (const auto it = live.find(r.id); it != live.end() && h.isAlive(it->second)) {
            e = it->second;
        } else {
            e = h.createEntity();
            if (!e) break; // cannot happen: the snapshot held as many entities as are alive now
            h.add(e, EditorId{r.id});
        }
        byId.emplace(r.id, e);
        if (r.name.empty()) h.remove<Name>(e);
        else h.add(e, Name{r.name});
        if (r.parent) h.setParent(e, byId[r.parent]);
        put(h, e, r.transform);
        put(h, e, r.render);
        put(h, e, r.light);
        put(h, e, r.camera);
        put(h, e, r.tick);
        put(h, e, r.primitive);
        put(h, e, r.material);
        put(h, e, r.model);
        put(h, e, r.modelNode);
        put(h, e, r.modelPrimitive);
        put(h, e, r.degrees);
    }
    scene.loaded.entities.clear();
    for (uint32_t id : s.loadedOrder)
        if (const auto it = byId.find(id); it != byId.end()) scene.loaded.entities.push_back(it->second);
    for (const auto& [key, value] : s.settings)
        if (registry.get(key) != value) (void)registry.set(key, value);
    if (!h.isAlive(state.selected)) state.selected = {};
}

void EditorHistory::collect(EditorScene& scene, EditorState& state) {
    if (state.retiredMeshes.empty() && state.retiredMaterials.empty()) return;
    std::unordered_set<MeshHandle> meshes;
    std::unordered_set<MaterialHandle> materials;
    const auto note = [&](const std::optional<Render>& r, const std::optional<SceneModelNode>& n) {
        if (r) meshes.insert(r->mesh), materials.insert(r->material);
        if (n) meshes.insert(n->mesh), materials.insert(n->material);
    };
    for (const Snapshot& s : mSteps)
        for (const EntityRecord& r : s.entities) note(r.render, r.modelNode);
    scene.hierarchy.each<Render>([&](Entity, Render& r) { meshes.insert(r.mesh), materials.insert(r.material); });
    scene.hierarchy.each<SceneModelNode>([&](Entity, SceneModelNode& n) {
        meshes.insert(n.mesh), materials.insert(n.material);
    });
    std::sort(state.retiredMeshes.begin(), state.retiredMeshes.end(),
              [](MeshHandle a, MeshHandle b) { return a.bits < b.bits; });
    state.retiredMeshes.erase(std::unique(state.retiredMeshes.begin(), state.retiredMeshes.end()),
                              state.retiredMeshes.end());
    std::erase_if(state.retiredMeshes, [&](MeshHandle m) {
        if (meshes.contains(m)) return false;
        auto& list = scene.loaded.meshes;
        if (const auto it = std::find(list.begin(), list.end(), m); it != list.end()) {
            list.erase(it);
            scene.render.destroy(m);
        }
        return true;
    });
    std::sort(state.retiredMaterials.begin(), state.retiredMaterials.end(),
              [](MaterialHandle a, MaterialHandle b) { return a.bits < b.bits; });
    state.retiredMaterials.erase(std::unique(state.retiredMaterials.begin(), state.retiredMaterials.end()),
                                 state.retiredMaterials.end());
    std::erase_if(state.retiredMaterials, [&](MaterialHandle m) {
        if (materials.contains(m)) return false;
        auto& list = scene.loaded.materials;
        if (const auto it = std::find(list.begin(), list.end(), m); it != list.end()) {
            list.erase(it);
            scene.render.destroy(m);
        }
        return true;
    });
}

void EditorHistory::publish(EditorState& state) const {
    state.canUndo = mCurrent > 0;
    state.canRedo = mCurrent + 1 < mSteps.size();
    state.dirty = state.pendingEdit || !mSaved || *mSaved != mCurrent;
}

void EditorHistory::record(EditorScene& scene, EditorState& state, const ParameterRegistry& registry) {
    if (mSteps.empty()) {
        mSteps.push_back(capture(scene, registry));
        mCurrent = 0;
        // A scene just opened is what its file holds, unless an edit came first.
        if (!state.pendingEdit) mSaved = 0;
        state.pendingEdit = false;
        publish(state);
        return;
    }
    if (!state.pendingEdit) return;
    state.pendingEdit = false;
    mSteps.resize(mCurrent + 1); // no redo past a new edit
    if (mSaved && *mSaved > mCurrent) mSaved.reset();
    mSteps.push_back(capture(scene, registry));
    mCurrent = mSteps.size() - 1;
    if (mSavedPending) {
        mSaved = mCurrent;
        mSavedPending = false;
    }
    while (mSteps.size() > 1 && (mSteps.size() > kMaxSteps || bytes() > kMaxBytes)) {
        mSteps.erase(mSteps.begin());
        --mCurrent;
        if (mSaved) mSaved = *mSaved == 0 ? std::optional<size_t>() : std::optional<size_t>(*mSaved - 1);
    }
    collect(scene, state);
    publish(state);
}

bool EditorHistory::undo(EditorScene& scene, EditorState& state, ParameterRegistry& registry) {
    record(scene, state, registry);
    if (mCurrent == 0) return false;
    --mCurrent;
    restore(mSteps[mCurrent], scene, state, registry);
    publish(state);
    return true;
}

bool EditorHistory::redo(EditorScene& scene, EditorState& state, ParameterRegistry& registry) {
    record(scene, state, registry);
    if (mCurrent + 1 >= mSteps.size()) return false;
    ++mCurrent;
    restore(mSteps[mCurrent], scene, state, registry);
    publish(state);
    return true;
}

void EditorHistory::markSaved(EditorState& state) {
    if (state.pendingEdit) {
        mSavedPending = true;
    } else {
        mSaved = mCurrent;
        mSavedPending = false;
    }
    publish(state);
}

} // namespace penumbra
