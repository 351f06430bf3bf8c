#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
// The sky as the camera sees it, over (azimuth from the sun, zenith angle): skyViewUv. Below
// the horizon rgb holds the planet's sunlit ground seen through the air and a the transmittance
// to it (skyViewLuminance adds the ground's skylight with it).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 2, rgba16f) uniform writeonly image2D outSkyView;
layout(constant_id = 0) const int kSteps = 30;

void main() {
    ivec2 size = imageSize(outSkyView);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    vec3 p = atmosphereCamera();
    float r = length(p);
    float viewZenith, azimuth;
    skyViewAngles((vec2(px) + 0.5) / vec2(size), r, viewZenith, azimuth);
    // A frame with +Y up at the camera and the sun's azimuth along +X.
    vec3 sunWorld = frame.sunDirection.xyz;
    vec2 sh = length(sunWorld.xz) > 1e-5 ? normalize(sunWorld.xz) : vec2(1.0, 0.0);
    vec3 east = vec3(sh.x, 0.0, sh.y), north = vec3(-sh.y, 0.0, sh.x);
    vec3 d = normalize(vec3(0.0, cos(viewZenith), 0.0) + sin(viewZenith) * (cos(azimuth) * east + sin(azimuth) * north));
    vec3 pos = vec3(0.0, r, 0.0);
    float t0, t1;
    vec3 throughput, lum = vec3(0.0);
    float groundSeen = 0.0;
    if (atmosphereSegment(pos, d, t0, t1)) {
        lum = integrateScattering(pos + d * t0, d, t1 - t0, sunWorld, kSteps, throughput);
        // Below the horizon: the planet's Lambertian ground, lit by the sun through the air.
        if (hitsGround(pos, d)) {
            vec3 g = pos + d * t1;
            float muGround = dot(normalize(g), sunWorld);
            lum += throughput * transmittanceToTop(length(g), muGround) * max(muGround, 0.0) *
                   atmosphere.groundAlbedo.rgb / kAtmospherePi;
            groundSeen = dot(throughput, vec3(1.0 / 3.0));
        }
    }
    imageStore(outSkyView, px, vec4(lum, groundSeen));
}
