#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "sky_luts.glsl"

// A compile-time choice: llvmpipe runs both sides of a branch even when it is uniform.
layout(constant_id = 0) const bool kShadowMapView = false;

layout(location = 0) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

void main() {
    if (kShadowMapView) outColor = vec4(shadowMapDebug(gl_FragCoord.xy), 1.0);
    else outColor = vec4(kPhysicalSky ? physicalSkyRadiance(normalize(inDirection)) : skyRadiance(inDirection), 1.0);
}
