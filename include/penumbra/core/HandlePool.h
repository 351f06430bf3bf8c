// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Handle.h"

#include <optional>
#include <vector>

namespace penumbra {

// Slots of T addressed by Handle<Tag>. Freed slots are reused with a bumped generation, so a
// stale handle is rejected by get()/contains(). The generation skips the value that would make
// a handle equal to the null handle. The pool grows without bound checks beyond 2^20 slots
// (create() returns a null handle when full).
template <class T, class Tag>
class HandlePool {
public:
    using HandleType = Handle<Tag>;

    HandleType create(T value) {
        uint32_t index;
        if (!mFree.empty()) {
            index = mFree.back();
            mFree.pop_back();
        } else {
            if (mSlots.size() > HandleType::kIndexMask - 1) return HandleType{};
            index = static_cast<uint32_t>(mSlots.size());
            mSlots.emplace_back();
            mGenerations.push_back(0);
        }
        mSlots[index].emplace(std::move(value));
        ++mLive;
        return HandleType::make(index, mGenerations[index]);
    }

    // Frees the slot; returns the value so the caller can release what it owns.
    std::optional<T> destroy(HandleType h) {
        if (!contains(h)) return std::nullopt;
        const uint32_t i = h.index();
        std::optional<T> out = std::move(mSlots[i]);
        mSlots[i].reset();
        uint32_t g = (mGenerations[i] + 1) & HandleType::kGenerationMask;
        if (HandleType::make(i, g).isNull()) g = 0;
        mGenerations[i] = g;
        mFree.push_back(i);
        --mLive;
        return out;
    }

    bool contains(HandleType h) const {
        if (h.isNull() || h.index() >= mSlots.size()) return false;
        return mGenerations[h.index()] == h.generation() && mSlots[h.index()].has_value();
    }

    T* get(HandleType h) { return contains(h) ? &*mSlots[h.index()] : nullptr; }
    const T* get(HandleType h) const { return contains(h) ? &*mSlots[h.index()] : nullptr; }

    size_t size() const { return mLive; }

    // Calls f(handle, value) for every live slot.
    template <class F>
    void forEach(F&& f) {
        for (uint32_t i = 0; i < mSlots.size(); ++i)
            if (mSlots[i]) f(HandleType::make(i, mGenerations[i]), *mSlots[i]);
    }
    template <class F>
    void forEach(F&& f) const {
        for (uint32_t i = 0; i < mSlots.size(); ++i)
            if (mSlots[i]) f(HandleType::make(i, mGenerations[i]), *mSlots[i]);
    }

private:
    std::vector<std::optional<T>> mSlots;
    std::vector<uint32_t> mGenerations;
    std::vector<uint32_t> mFree;
    size_t mLive = 0;
};

} // namespace penumbra
