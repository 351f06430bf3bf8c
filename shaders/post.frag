#version 460
#extension GL_GOOGLE_include_directive : require
#include "interop.h"
#include "tonemap.glsl"
#include "exposure_state.glsl"

// Options compiled in per pipeline variant (see ToneMapEffect.cpp): no per-pixel branching on them.
layout(constant_id = 0) const int kToneMapper = PENUMBRA_TONEMAP_ACES;
layout(constant_id = 1) const bool kGrading = false;
layout(constant_id = 2) const bool kNanView = false;
layout(constant_id = 3) const bool kAutoExposure = false; // the multiplier from the state buffer, not the push constant

layout(set = 0, binding = 0) uniform sampler2D hdrImage;
layout(set = 0, binding = 1, std430) readonly buffer State { PENUMBRA_EXPOSURE_STATE_MEMBERS; } exposure;
layout(push_constant) uniform Push { PostPush post; };

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 hdr = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
    if (kNanView) {
        // NaN/Inf view: magenta for NaN, cyan for Inf, red where the displayed value clips.
        if (any(isnan(hdr))) { outColor = vec4(1, 0, 1, 1); return; }
        if (any(isinf(hdr))) { outColor = vec4(0, 1, 1, 1); return; }
    }
    // A NaN or Inf pixel is shown black instead of spreading through later passes.
    if (any(isnan(hdr)) || any(isinf(hdr))) hdr = vec3(0.0);
    vec3 c = max(hdr, vec3(0.0)) * (kAutoExposure ? exposure.values.y : post.params.x);
    vec3 mapped = tonemap(c, kToneMapper, post.params.z);
    if (kGrading) mapped = gradeHsv(mapped, post.grading.x, post.grading.y, post.grading.z);
    if (kNanView && any(greaterThan(c, vec3(1.0)))) mapped = mix(mapped, vec3(1, 0, 0), 0.5);
    // The target is an sRGB format: the hardware encodes linear -> sRGB on store.
    outColor = vec4(mapped, 1.0);
}
