// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_TILE_BOUNDS_GLSL
#define PENUMBRA_TILE_BOUNDS_GLSL
#extension GL_KHR_shader_subgroup_arithmetic : require
// For compute groups of one per 16x16 screen tile (any group size). Needs culling.glsl.

shared uint sMinDepthBits;
shared uint sMaxDepthBits;
shared uint sTileLights;

// Every invocation of the group must call this with the nearest and farthest depth of the pixels
// it read that hold geometry (+inf and 0 when none do). Returns false when no pixel of the tile
// holds geometry; otherwise the tile's frustum piece between its nearest and farthest depth. Also
// zeroes sTileLights.
bool tileBounds(float nearestDepth, float farthestDepth, out Cell cell) {
    if (gl_LocalInvocationIndex == 0u) {
        sMinDepthBits = 0x7f800000u; // +inf: depths are non-negative, so their bits order as floats
        sMaxDepthBits = 0u;
        sTileLights = 0u;
    }
    barrier();
    // Reduced within each subgroup first: one shared atomic per subgroup instead of one per
    // invocation (on lavapipe the per-invocation atomics were a third of the culling pass).
    float nearest = subgroupMin(nearestDepth);
    float farthest = subgroupMax(farthestDepth);
    if (subgroupElect()) {
        atomicMin(sMinDepthBits, floatBitsToUint(nearest));
        atomicMax(sMaxDepthBits, floatBitsToUint(farthest));
    }
    barrier();
    if (sMinDepthBits > sMaxDepthBits) return false;
    vec2 p0 = vec2(gl_WorkGroupID.xy * uint(PENUMBRA_TILE_SIZE));
    vec2 p1 = min(p0 + float(PENUMBRA_TILE_SIZE), vec2(frame.debug.yz));
    cell = frustumPiece(p0, p1, linearDepth(uintBitsToFloat(sMinDepthBits)), linearDepth(uintBitsToFloat(sMaxDepthBits)));
    return true;
}
#endif
