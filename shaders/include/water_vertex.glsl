// SPDX-License-Identifier: MIT
// Body of water.vert and water_capture.vert: a rest grid displaced by the Gerstner sum.
#include "common.glsl"
#include "gerstner.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { DrawPush draw; };

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec2 outRestXz;

#ifdef PENUMBRA_CAPTURE_POSITIONS
// Test hook: every vertex writes its displaced world position (VK feature
// vertexPipelineStoresAndAtomics).
layout(set = 0, binding = 4) buffer Captured { vec4 capturedPositions[]; };
#endif

void main() {
    // The model matrix places the grid (translation and uniform scale of the rest XZ plane). The
    // waves' phases follow world coordinates, not camera-relative ones.
    vec2 rest = (draw.model * vec4(inPosition, 1.0)).xz + frame.worldOrigin.xz;
    vec3 world = gerstnerPosition(rest, frame.cameraPosition.w);
    world.xz -= frame.worldOrigin.xz;
    world.y += draw.model[3].y;
    outWorldPos = world;
    outRestXz = rest;
#ifdef PENUMBRA_CAPTURE_POSITIONS
    if (gl_VertexIndex < capturedPositions.length())
        capturedPositions[gl_VertexIndex] = vec4(world + frame.worldOrigin.xyz, 1.0);
#endif
    gl_Position = frame.viewProj * vec4(world, 1.0);
}
