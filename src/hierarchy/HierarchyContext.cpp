// SPDX-License-Identifier: MIT
#include "penumbra/hierarchy/HierarchyContext.h"

#include <algorithm>

namespace penumbra {

Entity HierarchyContext::createEntity(std::string name) {
    const Entity e = mNodes.create(Node{});
    if (e.isNull()) return e;
    if (!name.empty()) add(e, Name{std::move(name)});
    // A new root has no children, so appending keeps the order valid without a rebuild.
    if (!mOrderDirty) mOrder.push_back({e, kNoParent});
    return e;
}

void HierarchyContext::destroyEntity(Entity e) {
    Node* root = mNodes.get(e);
    if (!root) return;
    detachFromParent(e, *root);

    std::vector<Entity> doomed{e};
    for (size_t i = 0; i < doomed.size(); ++i) {
        const Node* node = mNodes.get(doomed[i]);
        doomed.insert(doomed.end(), node->children.begin(), node->children.end());
    }
    for (Entity d : doomed) {
        for (auto& [type, pool] : mPools) pool->remove(d);
        mNodes.destroy(d);
    }
    mOrderDirty = true;
}

std::string_view HierarchyContext::name(Entity e) const {
    const Name* n = get<Name>(e);
    return n ? std::string_view(n->value) : std::string_view();
}

bool HierarchyContext::setParent(Entity child, Entity parent) {
    Node* childNode = mNodes.get(child);
    if (!childNode) return false;
    if (!parent.isNull()) {
        if (!mNodes.contains(parent)) return false;
        for (Entity a = parent; !a.isNull(); a = mNodes.get(a)->parent)
            if (a == child) return false;
    }
    if (childNode->parent == parent) return true;

    detachFromParent(child, *childNode);
    childNode->parent = parent;
    if (!parent.isNull()) mNodes.get(parent)->children.push_back(child);
    mOrderDirty = true;
    return true;
}

Entity HierarchyContext::parent(Entity e) const {
    const Node* node = mNodes.get(e);
    return node ? node->parent : Entity{};
}

std::span<const Entity> HierarchyContext::children(Entity e) const {
    const Node* node = mNodes.get(e);
    return node ? std::span<const Entity>(node->children) : std::span<const Entity>();
}

std::vector<Entity> HierarchyContext::roots() const {
    std::vector<Entity> out;
    mNodes.forEach([&](Entity e, const Node& node) {
        if (node.parent.isNull()) out.push_back(e);
    });
    return out;
}

void HierarchyContext::updateTransforms(double timeSeconds, double dt) {
    if (ComponentPool<Tick>* ticks = findPool<Tick>()) {
        // Snapshot, since callbacks may change the Tick pool.
        mTickScratch.assign(ticks->entities().begin(), ticks->entities().end());
        for (Entity e : mTickScratch) {
            const Tick* tick = get<Tick>(e);
            Transform* transform = get<Transform>(e);
            if (!tick || !transform || !tick->callback) continue;
            // A copy, so a callback that removes its own Tick does not destroy itself mid-call.
            const TickCallback callback = tick->callback;
            callback(e, *transform, timeSeconds, dt);
        }
    }

    if (mOrderDirty) rebuildOrder();
    ComponentPool<Transform>* transforms = findPool<Transform>();
    if (!transforms) return;
    mWorldScratch.resize(mOrder.size());
    for (size_t i = 0; i < mOrder.size(); ++i) {
        const OrderEntry& entry = mOrder[i];
        const glm::mat4 parentWorld =
            entry.parentSlot == kNoParent ? glm::mat4(1.0f) : mWorldScratch[entry.parentSlot];
        if (Transform* t = transforms->get(entry.entity)) {
            t->world = parentWorld * t->local();
            mWorldScratch[i] = t->world;
        } else {
            mWorldScratch[i] = parentWorld;
        }
    }
}

void HierarchyContext::detachFromParent(Entity e, Node& node) {
    if (node.parent.isNull()) return;
    std::vector<Entity>& siblings = mNodes.get(node.parent)->children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), e));
    node.parent = Entity{};
}

void HierarchyContext::rebuildOrder() {
    mOrder.clear();
    std::vector<OrderEntry> stack;
    for (Entity root : roots()) {
        stack.push_back({root, kNoParent});
        while (!stack.empty()) {
            const OrderEntry entry = stack.back();
            stack.pop_back();
            const uint32_t slot = static_cast<uint32_t>(mOrder.size());
            mOrder.push_back(entry);
            const std::vector<Entity>& kids = mNodes.get(entry.entity)->children;
            for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back({*it, slot});
        }
    }
    mOrderDirty = false;
}

} // namespace penumbra
