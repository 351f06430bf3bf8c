#version 460
#extension GL_GOOGLE_include_directive : require
#define PENUMBRA_WRITES_GRID
#include "common.glsl"
#include "lights.glsl"
#include "culling.glsl"
#include "tile_bounds.glsl"
// Forward+ (Harada et al. 2012): one group per 16x16 tile bounds the tile by the depth pre-pass
// and lists every light whose range touches it.

layout(local_size_x = PENUMBRA_TILE_SIZE, local_size_y = PENUMBRA_TILE_SIZE) in;
layout(set = 1, binding = 0) uniform sampler2D sceneDepth;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    bool inside = all(lessThan(px, uvec2(frame.debug.yz)));
    float depth = inside ? texelFetch(sceneDepth, ivec2(px), 0).r : 1.0;
    Cell tile;
    bool any = tileBounds(depth, inside, tile);
    uint cell = gl_WorkGroupID.y * uint(frame.lightInfo.y) + gl_WorkGroupID.x;
    uint base = uint(frame.gridInfo.x) + cell * cellCapacity();
    if (any) {
        for (uint i = gl_LocalInvocationIndex; i < lightCount(); i += uint(PENUMBRA_TILE_SIZE * PENUMBRA_TILE_SIZE)) {
            if (!lightTouchesCell(lights[i], tile)) continue;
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
