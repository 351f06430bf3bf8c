// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_COMMON_GLSL
#define PENUMBRA_COMMON_GLSL
#include "interop.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 2) uniform samplerCube skyCube;
layout(set = 0, binding = 5) uniform sampler2D shadowMapDepth;


// Radiance seen along a world direction: the gradient cubemap, a glow around the sun and its disc.
vec3 skyRadiance(vec3 dir) {
    vec3 sunDir = frame.sunDirection.xyz;
    vec3 sunRadiance = frame.sunColor.rgb * frame.sunDirection.w;
    vec3 d = normalize(dir);
    vec3 base = texture(skyCube, d).rgb * frame.skyHorizon.rgb;
    // Dusk: the sky darkens as the sun sinks, and a band of the sun's colour rises along the
    // horizon on its side. Both vanish once the sun is higher than ~17 degrees.
    float low = 1.0 - smoothstep(0.0, 0.3, sunDir.y);
    base *= mix(0.1, 1.0, smoothstep(-0.1, 0.45, sunDir.y));
    float towardSun = 0.5 + 0.5 * dot(normalize(d.xz + vec2(1e-5)), normalize(sunDir.xz + vec2(1e-5)));
    base += low * sunRadiance * 0.5 * pow(1.0 - abs(d.y), 6.0) * towardSun * towardSun;
    float c = dot(d, sunDir);
    float glow = frame.skyParams.z * pow(max(c, 0.0), frame.skyParams.w);
    float disc = smoothstep(frame.skyParams.x - 0.00002, frame.skyParams.x + 0.00002, c);
    // The sun sets: everything the sun adds fades as it crosses the horizon.
    float aboveHorizon = smoothstep(-0.05, 0.02, sunDir.y);
    return base + aboveHorizon * sunRadiance * (glow * 0.05 + disc * frame.skyParams.y);
}
#endif
