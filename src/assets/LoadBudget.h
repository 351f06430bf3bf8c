// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace penumbra {

// Byte budget shared by every stage of one model load (file reads, decoded pixels, meshes).
class LoadBudget {
public:
    explicit LoadBudget(uint64_t limit) : mLimit(limit) {}

    // Reserves `bytes`; false (and nothing reserved) when that would exceed the limit.
    bool take(uint64_t bytes) {
        if (bytes > mLimit - mUsed) return false;
        mUsed += bytes;
        return true;
    }
    void give(uint64_t bytes) { mUsed = bytes > mUsed ? 0 : mUsed - bytes; }
    uint64_t used() const { return mUsed; }
    uint64_t limit() const { return mLimit; }

private:
    uint64_t mLimit;
    uint64_t mUsed = 0;
};

} // namespace penumbra
