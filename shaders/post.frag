#version 460
#extension GL_GOOGLE_include_directive : require
#include "interop.h"
#include "tonemap.glsl"

layout(set = 0, binding = 0) uniform sampler2D hdrImage;
layout(push_constant) uniform Push { PostPush post; };

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 hdr = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
    bool bad = any(isnan(hdr)) || any(isinf(hdr));
    if (post.params.w > 0.5) {
        // NaN/Inf view: magenta for NaN, cyan for Inf, red where the displayed value clips.
        if (any(isnan(hdr))) { outColor = vec4(1, 0, 1, 1); return; }
        if (any(isinf(hdr))) { outColor = vec4(0, 1, 1, 1); return; }
    }
    // A NaN or Inf pixel is shown black instead of spreading through later passes.
    if (bad) hdr = vec3(0.0);
    vec3 c = max(hdr, vec3(0.0)) * post.params.x;
    vec3 mapped = tonemap(c, int(post.params.y), post.params.z);
    if (post.grading.w > 0.5) mapped = gradeHsv(mapped, post.grading.x, post.grading.y, post.grading.z);
    if (post.params.w > 0.5 && any(greaterThan(c, vec3(1.0)))) mapped = mix(mapped, vec3(1, 0, 0), 0.5);
    // The target is an sRGB format: the hardware encodes linear -> sRGB on store.
    outColor = vec4(mapped, 1.0);
}
