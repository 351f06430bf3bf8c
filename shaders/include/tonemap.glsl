// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_TONEMAP_GLSL
#define PENUMBRA_TONEMAP_GLSL

// Narkowicz 2015 fit of the ACES filmic curve.
vec3 tonemapAces(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Extended Reinhard with a white point w (the input that maps to 1).
vec3 tonemapReinhard(vec3 x, float w) {
    return clamp(x * (1.0 + x / (w * w)) / (1.0 + x), 0.0, 1.0);
}

vec3 tonemap(vec3 x, int op, float whitePoint) {
    if (op == PENUMBRA_TONEMAP_ACES) return tonemapAces(x);
    if (op == PENUMBRA_TONEMAP_REINHARD) return tonemapReinhard(x, whitePoint);
    return clamp(x, 0.0, 1.0);
}
#endif
