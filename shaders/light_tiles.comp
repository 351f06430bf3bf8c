#version 460
#extension GL_GOOGLE_include_directive : require
#define PENUMBRA_WRITES_GRID
#include "common.glsl"
#include "lights.glsl"
#include "culling.glsl"
#include "tile_bounds.glsl"
// Forward+ (Harada et al. 2012): one group per 16x16 tile bounds the tile by the depth pre-pass
// and lists every light whose range touches it. Each invocation reads a 2x2 block of the tile: a
// quarter of the invocations, barriers and per-invocation setup of one per pixel (on lavapipe
// every invocation is a coroutine switched at each barrier).

const uint kSide = PENUMBRA_TILE_SIZE / 2;
layout(local_size_x = kSide, local_size_y = kSide) in;
layout(set = 1, binding = 0) uniform sampler2D sceneDepth;

void main() {
    uvec2 corner = gl_WorkGroupID.xy * uint(PENUMBRA_TILE_SIZE) + gl_LocalInvocationID.xy * 2u;
    float nearest = uintBitsToFloat(0x7f800000u), farthest = 0.0;
    for (uint j = 0u; j < 4u; ++j) {
        uvec2 px = corner + uvec2(j & 1u, j >> 1);
        if (any(greaterThanEqual(px, uvec2(frame.debug.yz)))) continue;
        float depth = texelFetch(sceneDepth, ivec2(px), 0).r;
        if (depth >= 1.0) continue; // nothing drawn
        nearest = min(nearest, depth);
        farthest = max(farthest, depth);
    }
    Cell tile;
    bool covered = tileBounds(nearest, farthest, tile);
    uint cell = gl_WorkGroupID.y * uint(frame.lightInfo.y) + gl_WorkGroupID.x;
    uint base = uint(frame.gridInfo.x) + cell * cellCapacity();
    if (covered) {
        for (uint i = gl_LocalInvocationIndex; i < lightCount(); i += kSide * kSide) {
            if (!lightTouchesCell(fetchLight(i), tile)) continue;
            uint k = atomicAdd(sTileLights, 1u);
            if (k < cellCapacity()) grid[base + k] = i;
        }
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        grid[cell] = sTileLights;
        if (sTileLights > cellCapacity()) atomicAdd(counters.overflowCells, 1u);
        atomicMax(counters.maxCellCount, sTileLights);
    }
}
