#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec2 ndc = inUv * 2.0 - 1.0;
    vec4 far = frame.invViewProj * vec4(ndc, 1.0, 1.0);
    vec4 near = frame.invViewProj * vec4(ndc, 0.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - near.xyz / near.w);
    outColor = vec4(skyRadiance(dir), 1.0);
}
