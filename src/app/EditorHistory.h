// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// An entity's identity across undo and redo (an entity destroyed and brought back gets a new
// handle but keeps its id).
struct EditorId {
    uint32_t value = 0;
};

// Undo and redo for every edit the editor makes: each step is a snapshot of the scene's entities
// (LoadedScene::entities with all their components, parents and child order) and of every
// parameter's value. Undo and redo put the scene back to a snapshot in place: entities that
// survive keep their handles, GPU meshes and materials are not rebuilt (edits retire them
// instead of destroying them, and collect() destroys those no step needs any more).
// Bound: at most kMaxSteps snapshots and about kMaxBytes of them; the oldest go first (the
// current state always stays).
class EditorHistory {
public:
    static constexpr size_t kMaxSteps = 100;
    static constexpr size_t kMaxBytes = size_t(64) << 20;

    // Forgets every step (a scene was loaded); the next record() takes the first snapshot.
    void clear();
    // Takes a snapshot when there is none yet, or as a new step when state.pendingEdit (dropping
    // the steps that could be redone); updates state.dirty, canUndo and canRedo.
    void record(EditorScene& scene, EditorState& state, const ParameterRegistry& registry);
    // Back / forward one step; false when there is none. Pending edits are recorded first.
    bool undo(EditorScene& scene, EditorState& state, ParameterRegistry& registry);
    bool redo(EditorScene& scene, EditorState& state, ParameterRegistry& registry);
    // The current step is what the scene's file holds (after record()).
    void markSaved(EditorState& state);
    size_t steps() const { return mSteps.size(); }
    size_t position() const { return mCurrent; }
    size_t bytes() const;

private:
    struct EntityRecord {
        uint32_t id = 0;
        uint32_t parent = 0; // 0: a root
        std::string name;
        std::optional<Transform> transform;
        std::optional<Render> render;
        std::optional<Light> light;
        std::optional<Camera> camera;
        std::optional<Tick> tick;
        std::optional<ScenePrimitive> primitive;
        std::optional<SceneMaterial> material;
        std::optional<SceneModel> model;
        std::optional<SceneModelNode> modelNode;
        std::optional<SceneModelPrimitive> modelPrimitive;
        std::optional<SceneRotationDegrees> degrees;
    };
    struct Snapshot {
        std::vector<EntityRecord> entities; // parents before children, children in order
        std::vector<uint32_t> loadedOrder;  // LoadedScene::entities
        std::vector<std::pair<std::string, std::string>> settings;
        size_t bytes = 0;
    };

    Snapshot capture(EditorScene& scene, const ParameterRegistry& registry);
    void restore(const Snapshot& s, EditorScene& scene, EditorState& state, ParameterRegistry& registry);
    void collect(EditorScene& scene, EditorState& state);
    void publish(EditorState& state) const;
    uint32_t idOf(HierarchyContext& h, Entity e);

    std::vector<Snapshot> mSteps;
    size_t mCurrent = 0;
    std::optional<size_t> mSaved; // the step the file holds; none once dropped
    bool mSavedPending = false;   // saved with an edit pending: the next step is the file's
    uint32_t mNextId = 1;
};

} // namespace penumbra
