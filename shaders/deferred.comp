#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "lights.glsl"
#include "gbuffer.glsl"
#include "deferred_shading.glsl"
// Deferred lighting as a compute dispatch, one invocation per pixel in 16x16 groups (one group
// per Forward+ tile, so a group reads one light list).

layout(local_size_x = PENUMBRA_TILE_SIZE, local_size_y = PENUMBRA_TILE_SIZE) in;
layout(set = 1, binding = 3, rgba16f) uniform writeonly image2D hdrOut;

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, frame.debug.yz))) return;
    imageStore(hdrOut, px, shadeDeferred(px));
}
