#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "lights.glsl"
#include "gbuffer.glsl"
#include "deferred_shading.glsl"
// Deferred lighting as a fullscreen fragment pass: the same shading as deferred.comp.

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() { outColor = shadeDeferred(ivec2(gl_FragCoord.xy)); }
