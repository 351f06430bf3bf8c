// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_INSTANCE_GLSL
#define PENUMBRA_INSTANCE_GLSL
// Vertex shaders only. Per-instance data of the frame (FrameResources::instances): instance i's
// world matrix (camera-relative) is the four RGBA32F texels 4i..4i+3, its columns. Every draw of
// scene.vert, shadow.vert and shadow_mask.vert reads its matrix here at gl_InstanceIndex (which
// includes the draw's firstInstance); DrawPush.model is left to the other vertex shaders.
layout(set = 0, binding = 18) uniform samplerBuffer instanceData;

mat4 instanceModel() {
    int base = gl_InstanceIndex * 4;
    return mat4(texelFetch(instanceData, base), texelFetch(instanceData, base + 1), texelFetch(instanceData, base + 2),
                texelFetch(instanceData, base + 3));
}
#endif
