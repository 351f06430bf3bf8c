#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(frame.debug.x == PENUMBRA_DEBUG_SHADOW_MAP ? shadowMapDebug(gl_FragCoord.xy) : skyRadiance(normalize(inDirection)), 1.0);
}
