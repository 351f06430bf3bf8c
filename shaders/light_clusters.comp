#version 460
#extension GL_GOOGLE_include_directive : require
#define PENUMBRA_WRITES_GRID
#include "common.glsl"
#include "lights.glsl"
#include "culling.glsl"
// Clustered shading (Olsson et al. 2012): a 16x9 screen grid times 24 exponential depth slices
// over the scene's depth range; every cell lists the lights whose range touches it. Needs no depth
// buffer. One group per screen cell (a column of 24 clusters): each light is tested against the
// column's side planes once, then against the boxes of the slices its depth range spans only,
// instead of against all 24 clusters.

layout(local_size_x = 64) in;
shared uint sCount[PENUMBRA_CLUSTERS_Z];
shared vec3 sLo[PENUMBRA_CLUSTERS_Z];
shared vec3 sHi[PENUMBRA_CLUSTERS_Z];

// View depths bounding slice s. Depths outside the sliced range fall into the first or last
// slice: those reach the camera's planes.
vec2 sliceDepths(uint s) {
    float first = frame.clusterInfo.x;
    float z0 = s == 0u ? frame.depthRange.x : first * exp(float(s) / frame.clusterInfo.z);
    float z1 = s + 1u == uint(frame.gridInfo.y) ? frame.depthRange.y : first * exp(float(s + 1u) / frame.clusterInfo.z);
    return vec2(z0, z1);
}

void main() {
    uvec2 c = gl_WorkGroupID.xy;
    vec2 size = vec2(frame.debug.yz);
    vec2 cells = vec2(PENUMBRA_CLUSTERS_X, PENUMBRA_CLUSTERS_Y);
    vec2 p0 = vec2(c) * size / cells;
    vec2 p1 = vec2(c + 1u) * size / cells;
    uint slices = uint(frame.gridInfo.y);
    if (gl_LocalInvocationIndex < slices) {
        uint s = gl_LocalInvocationIndex;
        vec2 z = sliceDepths(s);
        Cell piece = frustumPiece(p0, p1, z.x, z.y);
        sLo[s] = piece.lo;
        sHi[s] = piece.hi;
        sCount[s] = 0u;
    }
    barrier();
    // The side planes do not depend on the depths.
    Cell column = frustumPiece(p0, p1, 1.0, 2.0);
    uint firstCell = c.y * uint(PENUMBRA_CLUSTERS_X) + c.x; // slice s: firstCell + s * 16 * 9
    const uint kSliceStride = uint(PENUMBRA_CLUSTERS_X * PENUMBRA_CLUSTERS_Y);
    for (uint i = gl_LocalInvocationIndex; i < lightCount(); i += 64u) {
        vec4 sphere = cullingSphere(fetchLight(i));
        if (!sphereInsidePlanes(sphere, column.planes)) continue;
        // Slices the sphere's depth range spans, one more on each side against rounding in
        // clusterSlice; the box test decides.
        uint s0 = clusterSlice(-sphere.z - sphere.w), s1 = clusterSlice(-sphere.z + sphere.w);
        s0 = s0 > 0u ? s0 - 1u : 0u;
        s1 = min(s1 + 1u, slices - 1u);
        for (uint s = s0; s <= s1; ++s) {
            if (!sphereTouchesBox(sphere, sLo[s], sHi[s])) continue;
            uint k = atomicAdd(sCount[s], 1u);
            uint cell = firstCell + s * kSliceStride;
            if (k < cellCapacity()) grid[uint(frame.gridInfo.x) + cell * cellCapacity() + k] = i;
        }
    }
    barrier();
    if (gl_LocalInvocationIndex < slices) {
        uint n = sCount[gl_LocalInvocationIndex];
        grid[firstCell + gl_LocalInvocationIndex * kSliceStride] = n;
        if (n > cellCapacity()) atomicAdd(counters.overflowCells, 1u);
        atomicMax(counters.maxCellCount, n);
    }
}
