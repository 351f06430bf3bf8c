// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/hierarchy/Entity.h"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace penumbra {

// Type-erased view of a ComponentPool, so a context can strip every component of an entity.
class ComponentPoolBase {
public:
    virtual ~ComponentPoolBase() = default;
    // Removes e's component; no-op when e has none.
    virtual void remove(Entity e) = 0;
    virtual bool has(Entity e) const = 0;
    virtual size_t size() const = 0;
    // Entities holding a component, in dense (iteration) order.
    virtual std::span<const Entity> entities() const = 0;
};

// Sparse set of T keyed by Entity: sparse maps an entity index to a dense slot, dense holds the
// entities and components holds their values in the same order. Lookups compare the full handle,
// so a stale generation is rejected. Removal swaps the last element into the hole, so it
// reorders iteration. Pointers, references and spans are invalidated by add() and remove().
template <class T>
class ComponentPool final : public ComponentPoolBase {
public:
    // Adds or replaces e's component and returns it. An entry for the same index with another
    // generation (a stale entity) is replaced too. e must not be null.
    T& add(Entity e, T value) {
        const uint32_t index = e.index();
        if (index >= mSparse.size()) mSparse.resize(index + 1, kNoSlot);
        uint32_t& slot = mSparse[index];
        if (slot != kNoSlot) {
            mDense[slot] = e;
            mComponents[slot] = std::move(value);
            return mComponents[slot];
        }
        slot = static_cast<uint32_t>(mDense.size());
        mDense.push_back(e);
        mComponents.push_back(std::move(value));
        return mComponents.back();
    }

    void remove(Entity e) override {
        if (!has(e)) return;
        const uint32_t slot = mSparse[e.index()];
        const uint32_t last = static_cast<uint32_t>(mDense.size() - 1);
        if (slot != last) {
            mDense[slot] = mDense[last];
            mComponents[slot] = std::move(mComponents[last]);
            mSparse[mDense[slot].index()] = slot;
        }
        mDense.pop_back();
        mComponents.pop_back();
        mSparse[e.index()] = kNoSlot;
    }

    bool has(Entity e) const override {
        if (e.isNull() || e.index() >= mSparse.size()) return false;
        const uint32_t slot = mSparse[e.index()];
        return slot != kNoSlot && mDense[slot] == e;
    }

    // e's component, or nullptr when e has none (or is stale).
    T* get(Entity e) { return has(e) ? &mComponents[mSparse[e.index()]] : nullptr; }
    const T* get(Entity e) const { return has(e) ? &mComponents[mSparse[e.index()]] : nullptr; }

    size_t size() const override { return mDense.size(); }
    bool empty() const { return mDense.empty(); }

    // entities()[i] owns components()[i].
    std::span<const Entity> entities() const override { return mDense; }
    std::span<T> components() { return mComponents; }
    std::span<const T> components() const { return mComponents; }

    // Checks the sparse/dense invariants (for tests and debug checks).
    bool isConsistent() const {
        if (mDense.size() != mComponents.size()) return false;
        size_t mapped = 0;
        for (uint32_t index = 0; index < mSparse.size(); ++index) {
            const uint32_t slot = mSparse[index];
            if (slot == kNoSlot) continue;
            if (slot >= mDense.size() || mDense[slot].index() != index) return false;
            ++mapped;
        }
        for (uint32_t slot = 0; slot < mDense.size(); ++slot) {
            const Entity e = mDense[slot];
            if (e.isNull() || e.index() >= mSparse.size() || mSparse[e.index()] != slot) return false;
        }
        return mapped == mDense.size();
    }

private:
    static constexpr uint32_t kNoSlot = 0xFFFFFFFFu;

    std::vector<uint32_t> mSparse;
    std::vector<Entity> mDense;
    std::vector<T> mComponents;
};

} // namespace penumbra
