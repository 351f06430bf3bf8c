// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_SHADOW_COORD_GLSL
#define PENUMBRA_SHADOW_COORD_GLSL
// Needs `frame` (common.glsl).

// Sun shadow cascades (shadow.cascades, SceneConstants::cascades): 1 = one map over the scene,
// looked up at shadowCoord() interpolated from the vertices; 2..4 = cascades looked up per
// fragment (cascadeShadow in lighting.glsl).
layout(constant_id = 14) const int kCascades = 1;

// Where a surface point is looked up in the sun's shadow map: light-space xy in [-1, 1], depth z
// already lowered by the receiver bias. The point moves along its normal, toward the sun's side,
// by the normal offset; the bias is constant + slope-scaled by tan(angle to the sun), both in
// units of one texel's depth footprint. The receiver is biased here rather than with rasterizer
// depth bias, whose slope term differs between drivers (lavapipe's is orders of magnitude larger).
// The sun's projection is orthographic (affine), so there is no divide and the result may be
// computed per vertex and interpolated. n: unit normal, either side of the surface.
vec3 shadowCoord(vec3 worldPos, vec3 n) {
    float d = dot(n, frame.sunDirection.xyz);
    float ndl = clamp(abs(d), 0.02, 1.0);
    float tanTheta = min(sqrt(1.0 - ndl * ndl) / ndl, frame.shadowBias.z);
    float bias = frame.shadowBias.x + frame.shadowBias.y * tanTheta;
    vec3 towardSun = d < 0.0 ? -n : n;
    vec3 p = (frame.lightViewProj * vec4(worldPos + towardSun * frame.shadowParams.w, 1.0)).xyz;
    p.z -= bias;
    return p;
}
#endif
