// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <functional>

namespace penumbra {

// A typed 32-bit handle: 20-bit slot index + 12-bit generation. All ones is the null handle.
// The generation lets a pool reject a handle whose slot was freed and reused.
template <class Tag>
struct Handle {
    static constexpr uint32_t kIndexBits = 20;
    static constexpr uint32_t kIndexMask = (1u << kIndexBits) - 1u;
    static constexpr uint32_t kGenerationMask = (1u << (32 - kIndexBits)) - 1u;
    static constexpr uint32_t kNullBits = 0xFFFFFFFFu;

    uint32_t bits = kNullBits;

    static constexpr Handle make(uint32_t index, uint32_t generation) {
        return Handle{(index & kIndexMask) | ((generation & kGenerationMask) << kIndexBits)};
    }
    constexpr uint32_t index() const { return bits & kIndexMask; }
    constexpr uint32_t generation() const { return bits >> kIndexBits; }
    constexpr bool isNull() const { return bits == kNullBits; }
    constexpr explicit operator bool() const { return !isNull(); }
    friend constexpr bool operator==(Handle a, Handle b) { return a.bits == b.bits; }
    friend constexpr bool operator!=(Handle a, Handle b) { return a.bits != b.bits; }
    friend constexpr bool operator<(Handle a, Handle b) { return a.bits < b.bits; }
};

} // namespace penumbra

template <class Tag>
struct std::hash<penumbra::Handle<Tag>> {
    size_t operator()(penumbra::Handle<Tag> h) const noexcept { return std::hash<uint32_t>{}(h.bits); }
};
