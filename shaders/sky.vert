#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// The fullscreen triangle with each corner's world-space view direction, so the fragment shader
// only normalises an interpolated vector instead of unprojecting every pixel.
layout(location = 0) out vec3 outDirection;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    vec2 ndc = p * 2.0 - 1.0;
    vec4 far = frame.invViewProj * vec4(ndc, 1.0, 1.0);
    vec4 near = frame.invViewProj * vec4(ndc, 0.0, 1.0);
    outDirection = far.xyz / far.w - near.xyz / near.w;
    gl_Position = vec4(ndc, 1.0, 1.0);
}
