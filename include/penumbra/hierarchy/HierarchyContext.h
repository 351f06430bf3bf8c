// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/HandlePool.h"
#include "penumbra/hierarchy/ComponentPool.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Entity.h"

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <vector>

namespace penumbra {

// Entities, their parent/child links and one ComponentPool per component type. No Vulkan, no
// GLFW. Not thread-safe. Component pointers and spans returned here are invalidated by adding or
// removing a component of the same type (and by destroying an entity that has one).
class HierarchyContext {
public:
    HierarchyContext() = default;
    HierarchyContext(const HierarchyContext&) = delete;
    HierarchyContext& operator=(const HierarchyContext&) = delete;
    HierarchyContext(HierarchyContext&&) = delete;
    HierarchyContext& operator=(HierarchyContext&&) = delete;

    // New root entity; a non-empty name is stored as a Name component. Returns the null entity
    // when 2^20 - 1 entities are alive.
    Entity createEntity(std::string name = {});
    // Destroys e and all its descendants with their components. No-op for a dead handle.
    void destroyEntity(Entity e);
    bool isAlive(Entity e) const { return mNodes.contains(e); }
    size_t entityCount() const { return mNodes.size(); }
    // e's Name, or empty. The view lives until the next Name add/remove.
    std::string_view name(Entity e) const;

    // Makes child a child of parent (appended last), or a root when parent is null. Returns false,
    // changing nothing, when either handle is dead or parent is child or one of its descendants.
    bool setParent(Entity child, Entity parent);
    // Null for roots and dead entities.
    Entity parent(Entity e) const;
    // In insertion order; empty for dead entities. Invalidated by createEntity(), destroyEntity()
    // and setParent().
    std::span<const Entity> children(Entity e) const;
    // Root entities in slot order.
    std::vector<Entity> roots() const;

    // Adds or replaces e's T. Returns nullptr (and adds nothing) when e is dead.
    template <class T>
    T* add(Entity e, T value) {
        if (!isAlive(e)) return nullptr;
        return &poolFor<T>().add(e, std::move(value));
    }
    template <class T>
    T* get(Entity e) {
        ComponentPool<T>* pool = findPool<T>();
        return pool ? pool->get(e) : nullptr;
    }
    template <class T>
    const T* get(Entity e) const {
        const ComponentPool<T>* pool = findPool<T>();
        return pool ? pool->get(e) : nullptr;
    }
    template <class T>
    bool has(Entity e) const {
        return get<T>(e) != nullptr;
    }
    // Returns whether e had a T.
    template <class T>
    bool remove(Entity e) {
        ComponentPool<T>* pool = findPool<T>();
        if (!pool || !pool->has(e)) return false;
        pool->remove(e);
        return true;
    }
    // Calls f(Entity, Ts&...) for every entity that has all of Ts, walking the smallest pool.
    // f may remove components of Ts from the entity it is visiting, but must not add any Ts
    // component or destroy entities.
    template <class... Ts, class F>
    void each(F&& f) {
        static_assert(sizeof...(Ts) > 0, "each<> needs at least one component type");
        eachImpl<Ts...>(f, std::index_sequence_for<Ts...>{});
    }

    // Runs every Tick callback (entities with Tick and Transform), then sets Transform::world for
    // all entities in one parent-before-child pass: world = parentWorld * local(). An entity
    // without a Transform passes its parent's world (identity for roots) on to its children.
    // Callbacks may create/destroy entities and add/remove components; the Transform& they get is
    // valid only until they do.
    void updateTransforms(double timeSeconds, double dt);

private:
    struct Node {
        Entity parent;
        std::vector<Entity> children;
    };
    // Pre-order traversal of the forest; parentSlot indexes mOrder (kNoParent for roots).
    struct OrderEntry {
        Entity entity;
        uint32_t parentSlot;
    };
    static constexpr uint32_t kNoParent = 0xFFFFFFFFu;

    template <class T>
    ComponentPool<T>* findPool() {
        auto it = mPools.find(std::type_index(typeid(T)));
        return it == mPools.end() ? nullptr : static_cast<ComponentPool<T>*>(it->second.get());
    }
    template <class T>
    const ComponentPool<T>* findPool() const {
        auto it = mPools.find(std::type_index(typeid(T)));
        return it == mPools.end() ? nullptr : static_cast<const ComponentPool<T>*>(it->second.get());
    }
    template <class T>
    ComponentPool<T>& poolFor() {
        std::unique_ptr<ComponentPoolBase>& slot = mPools[std::type_index(typeid(T))];
        if (!slot) slot = std::make_unique<ComponentPool<T>>();
        return static_cast<ComponentPool<T>&>(*slot);
    }

    template <class... Ts, class F, size_t... Is>
    void eachImpl(F& f, std::index_sequence<Is...>) {
        const std::tuple<ComponentPool<Ts>*...> pools{findPool<Ts>()...};
        const ComponentPoolBase* bases[] = {std::get<Is>(pools)...};
        const ComponentPoolBase* smallest = bases[0];
        for (const ComponentPoolBase* base : bases) {
            if (!base) return;
            if (base->size() < smallest->size()) smallest = base;
        }
        // Backwards, so removing the visited entity's component only moves visited elements.
        const std::span<const Entity> list = smallest->entities();
        for (size_t i = list.size(); i-- > 0;) {
            if (i >= smallest->size()) continue;
            const Entity e = list[i];
            const std::tuple<Ts*...> items{std::get<Is>(pools)->get(e)...};
            if ((std::get<Is>(items) && ...)) f(e, *std::get<Is>(items)...);
        }
    }

    void detachFromParent(Entity e, Node& node);
    void rebuildOrder();

    HandlePool<Node, EntityTag> mNodes;
    std::unordered_map<std::type_index, std::unique_ptr<ComponentPoolBase>> mPools;
    std::vector<OrderEntry> mOrder;
    bool mOrderDirty = false;
    std::vector<glm::mat4> mWorldScratch;
    std::vector<Entity> mTickScratch;
};

} // namespace penumbra
