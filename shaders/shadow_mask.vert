#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "instance.glsl"

layout(push_constant) uniform Push { DrawPush draw; }; // emissiveColor.w: the cascade drawn

// Shadow casters with a masked material: their texture coordinates go on to the alpha test.
// Every attribute of the full vertex layout is declared: the pipeline binds them all.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 0) out vec2 outUv;

void main() {
    outUv = inUv;
    gl_Position = frame.cascadeViewProj[int(draw.emissiveColor.w)] * (instanceModel() * vec4(inPosition, 1.0));
}
