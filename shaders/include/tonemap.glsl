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

// Hable's Uncharted 2 curve, normalised so that the white point w maps to 1.
vec3 hableCurve(vec3 x) {
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}
vec3 tonemapHable(vec3 x, float w) {
    return clamp(hableCurve(x) / hableCurve(vec3(w)), 0.0, 1.0);
}

// Khronos PBR Neutral (2024 reference implementation).
vec3 tonemapNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

vec3 tonemap(vec3 x, int op, float whitePoint) {
    if (op == PENUMBRA_TONEMAP_ACES) return tonemapAces(x);
    if (op == PENUMBRA_TONEMAP_REINHARD) return tonemapReinhard(x, whitePoint);
    if (op == PENUMBRA_TONEMAP_HABLE) return tonemapHable(x, whitePoint);
    if (op == PENUMBRA_TONEMAP_NEUTRAL) return clamp(tonemapNeutral(x), 0.0, 1.0);
    return clamp(x, 0.0, 1.0);
}

// HSV grading of a display-referred colour in [0, 1]: hue rotated by `hueTurns`, saturation
// and value scaled.
vec3 rgbToHsv(vec3 c) {
    float mx = max(c.r, max(c.g, c.b)), mn = min(c.r, min(c.g, c.b));
    float delta = mx - mn;
    float h = 0.0;
    if (delta > 0.0) {
        if (mx == c.r) h = mod((c.g - c.b) / delta, 6.0);
        else if (mx == c.g) h = (c.b - c.r) / delta + 2.0;
        else h = (c.r - c.g) / delta + 4.0;
        h /= 6.0;
    }
    return vec3(h, mx > 0.0 ? delta / mx : 0.0, mx);
}
vec3 hsvToRgb(vec3 hsv) {
    vec3 k = mod(vec3(5.0, 3.0, 1.0) + hsv.x * 6.0, 6.0);
    return hsv.z - hsv.z * hsv.y * clamp(min(k, 4.0 - k), 0.0, 1.0);
}
vec3 gradeHsv(vec3 c, float hueTurns, float saturation, float value) {
    vec3 hsv = rgbToHsv(c);
    hsv.x = fract(hsv.x + hueTurns);
    hsv.y = clamp(hsv.y * saturation, 0.0, 1.0);
    hsv.z = clamp(hsv.z * value, 0.0, 1.0);
    return hsvToRgb(hsv);
}
#endif
