#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
// Hillaire's multiple-scattering LUT: for a point at each altitude and sun zenith angle, the
// second-order luminance L2 and the transfer f_ms of an isotropic medium over the sphere of
// directions; Psi_ms = L2 / (1 - f_ms) sums every higher order as a geometric series.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 1, rgba16f) uniform writeonly image2D outMultiScattering;
layout(constant_id = 0) const int kDirections = 8; // per axis: 64 directions
layout(constant_id = 1) const int kSteps = 20;

void main() {
    ivec2 size = imageSize(outMultiScattering);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    vec2 uv = (vec2(px) + 0.5) / vec2(size);
    float muSun = uv.x * 2.0 - 1.0;
    float r = mix(atmosphereBottom() + 1e-3, atmosphereTop() - 1e-3, uv.y);
    vec3 p = vec3(0.0, r, 0.0);
    vec3 sun = vec3(sqrt(max(1.0 - muSun * muSun, 0.0)), muSun, 0.0);
    const float isotropic = 1.0 / (4.0 * kAtmospherePi);
    vec3 l2 = vec3(0.0), fms = vec3(0.0);
    for (int i = 0; i < kDirections; ++i)
        for (int j = 0; j < kDirections; ++j) {
            // Uniform over the sphere: cos(theta) and phi on a midpoint grid.
            float c = 1.0 - 2.0 * (float(i) + 0.5) / float(kDirections);
            float phi = 2.0 * kAtmospherePi * (float(j) + 0.5) / float(kDirections);
            float s = sqrt(max(1.0 - c * c, 0.0));
            vec3 d = vec3(s * cos(phi), c, s * sin(phi));
            float tGround = raySphere(p, d, atmosphereBottom());
            float tTop = raySphere(p, d, atmosphereTop());
            float tMax = tGround > 0.0 ? tGround : max(tTop, 0.0);
            float dt = tMax / float(kSteps);
            vec3 throughput = vec3(1.0), lum = vec3(0.0), transfer = vec3(0.0);
            for (int k = 0; k < kSteps; ++k) {
                vec3 x = p + d * ((float(k) + 0.5) * dt);
                float rx = length(x);
                AtmosphereMedium m = mediumAt(rx - atmosphereBottom());
                vec3 scattering = m.rayleigh + vec3(m.mie);
                vec3 stepT = exp(-m.extinction * dt);
                vec3 toSun = transmittanceToTop(rx, dot(x, sun) / rx);
                vec3 inScatter = scattering * isotropic * toSun;
                // The step's integral of throughput * source for a constant medium.
                vec3 integral = (1.0 - stepT) / max(m.extinction, vec3(1e-9));
                lum += throughput * inScatter * integral;
                transfer += throughput * scattering * integral;
                throughput *= stepT;
            }
            if (tGround > 0.0) {
                vec3 g = p + d * tGround;
                float muGround = dot(normalize(g), sun);
                lum += throughput * transmittanceToTop(length(g), muGround) * max(muGround, 0.0) *
                       atmosphere.groundAlbedo.rgb / kAtmospherePi;
            }
            l2 += lum;
            fms += transfer * isotropic * 4.0 * kAtmospherePi;
        }
    float n = float(kDirections * kDirections);
    l2 /= n;
    fms /= n;
    imageStore(outMultiScattering, px, vec4(l2 / max(1.0 - fms, vec3(1e-3)), 1.0));
}
