// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace penumbra {

// What the pipeline stages processed in one pass of one frame (Vulkan pipeline statistics):
// the counts the floor model multiplies by the device's unit costs (`--bench floor`).
struct PassCounters {
    uint64_t vertices = 0;                  // input assembly: vertices read
    uint64_t primitives = 0;                // input assembly: triangles assembled
    uint64_t vertexShaderInvocations = 0;   // vertices shaded (cache misses of the vertex reuse)
    uint64_t clippingInvocations = 0;       // triangles reaching clipping
    uint64_t clippingPrimitives = 0;        // triangles leaving clipping (before culling)
    uint64_t fragmentShaderInvocations = 0; // fragments shaded (a depth-only pass may count 0)
    uint64_t computeShaderInvocations = 0;
    bool valid = false; // false: the pass did not run or the device cannot count
};

} // namespace penumbra
