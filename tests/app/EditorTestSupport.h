// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "scene/SceneComponents.h"

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

inline std::string sceneFile(const std::string& name) {
    return std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/" + name + ".json";
}

// What a scene file can say about one live entity.
struct EntityState {
    std::string name;
    std::string parent; // the parent's name; empty for roots
    glm::vec3 position{0.0f}, scale{1.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    std::optional<PrimitiveDescription> primitive;
    std::optional<MaterialDescription> material;
    bool castShadows = true;
};

// Every live entity of the scene but its camera and sun, in loaded.entities order.
inline std::vector<EntityState> liveEntities(const LoadedScene& loaded, const HierarchyContext& h) {
    std::vector<EntityState> out;
    for (Entity e : loaded.entities) {
        if (!h.isAlive(e) || e == loaded.camera || e == loaded.sun) continue;
        EntityState s{.name = std::string(h.name(e))};
        if (const Entity p = h.parent(e)) s.parent = std::string(h.name(p));
        if (const Transform* t = h.get<Transform>(e)) {
            s.position = t->position;
            s.rotation = t->rotation;
            s.scale = t->scale;
        }
        if (const ScenePrimitive* p = h.get<ScenePrimitive>(e)) s.primitive = p->desc;
        if (const SceneMaterial* m = h.get<SceneMaterial>(e)) s.material = m->desc;
        if (const Render* r = h.get<Render>(e)) s.castShadows = r->castShadows;
        out.push_back(s);
    }
    return out;
}

inline void expectNear(glm::vec3 a, glm::vec3 b, const std::string& what, float eps = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, eps) << what;
    EXPECT_NEAR(a.y, b.y, eps) << what;
    EXPECT_NEAR(a.z, b.z, eps) << what;
}

// Same rotation (q and -q are the same rotation).
inline void expectSameRotation(glm::quat a, glm::quat b, const std::string& what) {
    EXPECT_NEAR(std::abs(glm::dot(a, b)), 1.0f, 1e-5f) << what;
}

inline void expectSameEntities(const std::vector<EntityState>& a, const std::vector<EntityState>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        const std::string what = "entity " + std::to_string(i) + " '" + a[i].name + "'";
        EXPECT_EQ(a[i].name, b[i].name) << what;
        EXPECT_EQ(a[i].parent, b[i].parent) << what;
        expectNear(a[i].position, b[i].position, what + " position");
        expectSameRotation(a[i].rotation, b[i].rotation, what + " rotation");
        expectNear(a[i].scale, b[i].scale, what + " scale");
        EXPECT_EQ(a[i].primitive, b[i].primitive) << what;
        EXPECT_EQ(a[i].material, b[i].material) << what;
        EXPECT_EQ(a[i].castShadows, b[i].castShadows) << what;
    }
}

} // namespace penumbra
