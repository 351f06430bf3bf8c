#version 460
#extension GL_GOOGLE_include_directive : require
#define PENUMBRA_WRITES_GRID
#include "common.glsl"
#include "lights.glsl"
#include "culling.glsl"
// Clustered shading (Olsson et al. 2012): one group per cell of a 16x9 screen grid times 24
// exponential depth slices over the scene's depth range lists every light whose range touches the
// cell. Needs no depth buffer.

layout(local_size_x = 64) in;
shared uint sClusterLights;

void main() {
    if (gl_LocalInvocationIndex == 0u) sClusterLights = 0u;
    barrier();
    uvec3 c = gl_WorkGroupID;
    vec2 size = vec2(frame.debug.yz);
    vec2 cells = vec2(PENUMBRA_CLUSTERS_X, PENUMBRA_CLUSTERS_Y);
    vec2 p0 = vec2(c.xy) * size / cells;
    vec2 p1 = vec2(c.xy + 1u) * size / cells;
    // Depths outside the sliced range fall into the first or last slice: those reach the planes.
    float first = frame.clusterInfo.x;
    float z0 = c.z == 0u ? frame.depthRange.x : first * exp(float(c.z) / frame.clusterInfo.z);
    float z1 = c.z + 1u == uint(frame.gridInfo.y) ? frame.depthRange.y : first * exp(float(c.z + 1u) / frame.clusterInfo.z);
    Cell cluster = frustumPiece(p0, p1, z0, z1);
    uint cell = (c.z * uint(PENUMBRA_CLUSTERS_Y) + c.y) * uint(PENUMBRA_CLUSTERS_X) + c.x;
    uint base = uint(frame.gridInfo.x) + cell * cellCapacity();
    for (uint i = gl_LocalInvocationIndex; i < lightCount(); i += 64u) {
        if (!lightTouchesCell(fetchLight(i), cluster)) continue;
        uint k = atomicAdd(sClusterLights, 1u);
        if (k < cellCapacity()) grid[base + k] = i;
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        grid[cell] = sClusterLights;
        if (sClusterLights > cellCapacity()) atomicAdd(counters.overflowCells, 1u);
        atomicMax(counters.maxCellCount, sClusterLights);
    }
}
