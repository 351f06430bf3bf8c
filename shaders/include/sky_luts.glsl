// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_SKY_LUTS_GLSL
#define PENUMBRA_SKY_LUTS_GLSL
// The atmosphere's uniforms and LUTs in the frame set (AtmospherePass computes them). Needs
// common.glsl.

// The sky from the LUTs (sky.model = physical) and haze on surfaces (aerial perspective).
layout(constant_id = 9) const bool kPhysicalSky = false;
layout(constant_id = 10) const bool kAerialPerspective = false;
layout(set = 0, binding = 10) uniform Atmosphere { AtmosphereUniforms atmosphere; };
layout(set = 0, binding = 11) uniform sampler2D transmittanceLut;
layout(set = 0, binding = 12) uniform sampler2D multiScatteringLut;
layout(set = 0, binding = 13) uniform sampler2D skyViewLut;
layout(set = 0, binding = 14) uniform sampler3D aerialPerspectiveLut;
layout(set = 0, binding = 15) uniform sampler2D skyIrradianceLut; // 1x1: the sky's irradiance on the ground
#include "atmosphere.glsl"

// Transmittance from a point at radius r toward the top of the atmosphere along cosine mu; 0
// when the ray meets the ground.
vec3 transmittanceToTop(float r, float mu) {
    float bottom = atmosphereBottom();
    float sinHorizon = bottom / r;
    float muHorizon = -sqrt(max(1.0 - sinHorizon * sinHorizon, 0.0));
    if (mu < muHorizon) return vec3(0.0);
    return textureLod(transmittanceLut, transmittanceUv(r, mu), 0.0).rgb;
}

vec3 multipleScattering(float r, float muSun) {
    return textureLod(multiScatteringLut, multiScatteringUv(r, muSun), 0.0).rgb;
}
// In-scattered luminance along p + t d, 0 < t < tMax, in `steps` steps: single scattering of
// the sun (its transmittance from the LUT, zero in the planet's shadow) plus every higher order
// through the multiple-scattering LUT. `throughput` returns the transmittance over the segment.
vec3 integrateScattering(vec3 p, vec3 d, float tMax, vec3 sun, int steps, out vec3 throughput) {
    float c = dot(d, sun);
    float phaseR = rayleighPhaseFunction(c), phaseM = miePhaseFunction(c, atmosphere.mie.w);
    throughput = vec3(1.0);
    vec3 lum = vec3(0.0);
    float t0 = 0.0;
    for (int k = 0; k < steps; ++k) {
        // Steps grow with t: the density falls with altitude along most rays.
        float f = (float(k) + 1.0) / float(steps);
        float t1 = tMax * f * f;
        float dt = t1 - t0;
        vec3 x = p + d * (t0 + 0.5 * dt);
        t0 = t1;
        float rx = length(x);
        AtmosphereMedium m = mediumAt(rx - atmosphereBottom());
        float muSun = dot(x, sun) / rx;
        vec3 toSun = transmittanceToTop(rx, muSun);
        vec3 source = (m.rayleigh * phaseR + m.mie * phaseM) * toSun +
                      multipleScattering(rx, muSun) * (m.rayleigh + vec3(m.mie));
        vec3 stepT = exp(-m.extinction * dt);
        lum += throughput * source * (1.0 - stepT) / max(m.extinction, vec3(1e-9));
        throughput *= stepT;
    }
    return lum;
}

// The sky-view LUT's luminance toward a world direction from the camera.
vec3 skyViewLuminance(vec3 d) {
    vec3 p = atmosphereCamera();
    float r = length(p);
    vec3 up = p / r;
    float viewZenith = acos(clamp(dot(d, up), -1.0, 1.0));
    vec3 sun = frame.sunDirection.xyz;
    vec2 dh = d.xz, sh = sun.xz;
    float azimuth = 0.0;
    if (dot(dh, dh) > 1e-10 && dot(sh, sh) > 1e-10)
        azimuth = acos(clamp(dot(normalize(dh), normalize(sh)), -1.0, 1.0));
    vec4 lut = textureLod(skyViewLut, skyViewUv(r, viewZenith, azimuth), 0.0);
    // The planet's ground also reflects the sky (a: how much of the ground the view sees).
    vec3 skylight = textureLod(skyIrradianceLut, vec2(0.5), 0.0).rgb;
    return lut.rgb + lut.a * atmosphere.groundAlbedo.rgb / kAtmospherePi * skylight;
}

// Aerial perspective of a surface seen at `distance` km along the view through the pixel at
// window point fragCoord: rgb in-scattered luminance, a = transmittance (mean of the channels).
vec4 aerialPerspective(vec2 fragCoord, float distance) {
    vec2 uv = fragCoord / vec2(frame.debug.yz);
    float slice = distance / atmosphere.aerial.x;
    // Slices are centred at (k + 0.5) / n of the range; nearer than the first, scale toward none.
    float w = clamp(slice * atmosphere.aerial.y, 0.0, 1.0);
    vec4 ap = textureLod(aerialPerspectiveLut, vec3(uv, clamp(slice, 0.5 / atmosphere.aerial.y, 1.0)), 0.0);
    return vec4(ap.rgb * w, mix(1.0, ap.a, w));
}
// The sky's radiance toward d, without the sun's disc (what surfaces reflect): the sky-view LUT
// times the sun's illuminance, or the painted gradient.
vec3 environmentRadiance(vec3 d) {
    if (!kPhysicalSky) return skyRadiance(d);
    return skyViewLuminance(d) * atmosphere.sunIlluminance.rgb;
}

// The sky with the sun's disc, limb-darkened (I(mu) = 1 - 0.6 (1 - mu), Eddington), its
// luminance such that the disc delivers the sun's illuminance times the transmittance.
vec3 physicalSkyRadiance(vec3 d) {
    vec3 sky = environmentRadiance(d);
    vec3 p = atmosphereCamera();
    vec3 sun = frame.sunDirection.xyz;
    float radius = max(atmosphere.sunIlluminance.w, 1e-4);
    float c = dot(d, sun);
    if (c < cos(radius) || hitsGround(p, d)) return sky;
    float x = min(acos(clamp(c, -1.0, 1.0)) / radius, 1.0);
    float limb = 1.0 - 0.6 * (1.0 - sqrt(1.0 - x * x));
    float r = length(p);
    vec3 t = transmittanceToTop(r, dot(p, sun) / r);
    float solidAngle = kAtmospherePi * radius * radius * (1.0 - 0.6 / 3.0);
    return sky + atmosphere.sunIlluminance.rgb * t * (limb / solidAngle);
}

// A surface's radiance as the camera sees it through `distance` km of air at window point
// fragCoord (identity unless kAerialPerspective).
vec3 withAerialPerspective(vec3 color, vec2 fragCoord, float distance) {
    if (!kAerialPerspective) return color;
    vec4 ap = aerialPerspective(fragCoord, distance);
    return color * ap.a + ap.rgb * atmosphere.sunIlluminance.rgb;
}

#endif
