#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
// The sky's irradiance on a horizontal ground under the camera: the sky-view LUT's upper
// hemisphere times cos(zenith), summed on a midpoint grid (the LUT is symmetric about the sun's
// azimuth, so half the azimuths, twice). The planet's ground in the sky-view LUT is lit by it.
layout(local_size_x = 1) in;
layout(set = 1, binding = 4, rgba16f) uniform writeonly image2D outIrradiance;
const int kZenithSteps = 64, kAzimuthSteps = 64;

void main() {
    float r = length(atmosphereCamera());
    vec3 sum = vec3(0.0);
    float dTheta = 0.5 * kAtmospherePi / float(kZenithSteps), dPhi = kAtmospherePi / float(kAzimuthSteps);
    for (int i = 0; i < kZenithSteps; ++i) {
        float theta = (float(i) + 0.5) * dTheta;
        float w = cos(theta) * sin(theta) * dTheta * dPhi * 2.0;
        for (int j = 0; j < kAzimuthSteps; ++j) {
            float phi = (float(j) + 0.5) * dPhi;
            sum += textureLod(skyViewLut, skyViewUv(r, theta, phi), 0.0).rgb * w;
        }
    }
    imageStore(outIrradiance, ivec2(0), vec4(sum, 1.0));
}
