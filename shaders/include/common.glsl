// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_COMMON_GLSL
#define PENUMBRA_COMMON_GLSL
#include "interop.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 2) uniform samplerCube skyCube;

// Radiance seen along a world direction: the gradient cubemap, a glow around the sun and its disc.
vec3 skyRadiance(vec3 dir) {
    vec3 sunDir = frame.sunDirection.xyz;
    vec3 sunRadiance = frame.sunColor.rgb * frame.sunDirection.w;
    vec3 base = texture(skyCube, dir).rgb * frame.skyHorizon.rgb;
    float c = dot(normalize(dir), sunDir);
    float glow = frame.skyParams.z * pow(max(c, 0.0), frame.skyParams.w);
    float disc = smoothstep(frame.skyParams.x - 0.00002, frame.skyParams.x + 0.00002, c);
    // The sun sets: everything the sun adds fades as it crosses the horizon.
    float aboveHorizon = smoothstep(-0.05, 0.02, sunDir.y);
    return base + aboveHorizon * sunRadiance * (glow * 0.05 + disc * frame.skyParams.y);
}
#endif
