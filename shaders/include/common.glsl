// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_COMMON_GLSL
#define PENUMBRA_COMMON_GLSL
#include "interop.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 5) uniform sampler2D shadowMapDepth;

// False when the sun adds no direct light (dark, or below the horizon): its terms in the lighting
// and the sky are then exactly zero, and lavapipe would still pay for them on every pixel.
layout(constant_id = 6) const bool kSunLit = true;

// The sky's base gradient: zenith blue to a pale horizon, darker ground below. Evaluated per
// pixel: cheaper than sampling a cubemap of it on lavapipe, and exact.
vec3 skyGradient(vec3 d) {
    const vec3 zenith = vec3(0.08, 0.25, 0.75);
    const vec3 horizon = vec3(0.5, 0.65, 0.9);
    const vec3 ground = vec3(0.25, 0.23, 0.2);
    return d.y >= 0.0 ? mix(horizon, zenith, sqrt(d.y)) : mix(horizon, ground, min(1.0, -d.y * 4.0));
}

// Radiance seen along a world direction: the gradient, a dusk band along the horizon on
// the sun's side, a glow around the sun and its disc. Terms that depend on the sun alone are
// computed once a frame on the CPU (FrameUniformsBuilder), not per pixel.
vec3 skyRadiance(vec3 dir) {
    vec3 d = normalize(dir);
    vec3 sunRadiance = frame.sunColor.rgb * frame.sunDirection.w;
    vec3 sky = skyGradient(d) * frame.skyHorizon.rgb;
    if (!kSunLit) return sky;
    float dusk = frame.skyHorizon.w;
    if (dusk > 0.0) {
        float towardSun = 0.5 + 0.5 * dot(normalize(d.xz + vec2(1e-5)), frame.skySun.xy);
        float h = 1.0 - abs(d.y);
        float h2 = h * h;
        sky += dusk * sunRadiance * (0.5 * h2 * h2 * h2) * (towardSun * towardSun);
    }
    // sunRadiance already fades as the sun sets (SceneView::sunIntensity), the disc and glow with it.
    float c = dot(d, frame.sunDirection.xyz);
    float glow = c > 0.0 ? frame.skyParams.z * pow(c, frame.skyParams.w) : 0.0;
    float disc = smoothstep(frame.skyParams.x - 0.00002, frame.skyParams.x + 0.00002, c);
    sky += sunRadiance * (glow * 0.05 + disc * frame.skyParams.y);
    return sky;
}
#endif
