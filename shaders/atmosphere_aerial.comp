#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
// Aerial perspective over camera froxels: per screen cell (x, y), slice k holds the in-scattered
// luminance and transmittance from the camera to (k + 0.5) / slices of atmosphere.aerial.x km.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 3, rgba16f) uniform writeonly image3D outAerial;

void main() {
    ivec3 size = imageSize(outAerial);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    vec2 ndc = (vec2(px) + 0.5) / vec2(size.xy) * 2.0 - 1.0;
    vec4 far = frame.invViewProj * vec4(ndc, 1.0, 1.0);
    // Camera-relative rendering: world positions in the frame are relative to the camera.
    vec3 d = normalize(far.xyz / far.w - frame.cameraPosition.xyz);
    vec3 p = atmosphereCamera();
    vec3 sun = frame.sunDirection.xyz;
    float c = dot(d, sun);
    float phaseR = rayleighPhaseFunction(c), phaseM = miePhaseFunction(c, atmosphere.mie.w);
    float sliceLength = atmosphere.aerial.x / float(size.z);
    vec3 throughput = vec3(1.0), lum = vec3(0.0);
    for (int k = 0; k < size.z; ++k) {
        // Integrate to the slice's centre, then store; two half steps per slice.
        for (int half_ = 0; half_ < 2; ++half_) {
            float t = (float(k) + 0.25 + 0.5 * float(half_)) * sliceLength;
            vec3 x = p + d * t;
            float rx = length(x);
            float dt = 0.5 * sliceLength;
            if (rx < atmosphereBottom()) continue;
            AtmosphereMedium m = mediumAt(rx - atmosphereBottom());
            float muSun = dot(x, sun) / rx;
            vec3 source = (m.rayleigh * phaseR + m.mie * phaseM) * transmittanceToTop(rx, muSun) +
                          multipleScattering(rx, muSun) * (m.rayleigh + vec3(m.mie));
            vec3 stepT = exp(-m.extinction * dt);
            lum += throughput * source * (1.0 - stepT) / max(m.extinction, vec3(1e-9));
            throughput *= stepT;
            if (half_ == 0) imageStore(outAerial, ivec3(px, k), vec4(lum, dot(throughput, vec3(1.0 / 3.0))));
        }
    }
}
