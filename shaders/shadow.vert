#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "instance.glsl"

layout(push_constant) uniform Push { DrawPush draw; }; // emissiveColor.w: the cascade drawn

layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = frame.cascadeViewProj[int(draw.emissiveColor.w)] * (instanceModel() * vec4(inPosition, 1.0));
}
