#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
// Transmittance to the top of the atmosphere over (r, mu) (transmittanceUv).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 0, rgba16f) uniform writeonly image2D outTransmittance;
layout(constant_id = 0) const int kSteps = 40;

void main() {
    ivec2 size = imageSize(outTransmittance);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    float r, mu;
    transmittanceRMu((vec2(px) + 0.5) / vec2(size), r, mu);
    vec3 p = vec3(0.0, r, 0.0), d = vec3(sqrt(max(1.0 - mu * mu, 0.0)), mu, 0.0);
    float tMax = max(raySphere(p, d, atmosphereTop()), 0.0);
    vec3 depth = vec3(0.0);
    float dt = tMax / float(kSteps);
    for (int i = 0; i < kSteps; ++i) {
        vec3 x = p + d * ((float(i) + 0.5) * dt);
        depth += mediumAt(length(x) - atmosphereBottom()).extinction * dt;
    }
    imageStore(outTransmittance, px, vec4(exp(-depth), 1.0));
}
