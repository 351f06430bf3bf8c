// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_ATMOSPHERE_GLSL
#define PENUMBRA_ATMOSPHERE_GLSL
// Hillaire 2020, "A Scalable and Production Ready Sky and Atmosphere Rendering Technique": the
// atmosphere's functions shared by the LUT passes (atmosphere_*.comp) and the shaders that read
// the LUTs. Lengths in km, positions relative to the planet's centre (+Y up at the camera).
// Every luminance is per unit of the sun's illuminance at the top of the atmosphere.
// Needs `atmosphere` (AtmosphereUniforms) declared by the includer.

const float kAtmospherePi = 3.14159265358979;

float atmosphereBottom() { return atmosphere.radii.x; }
float atmosphereTop() { return atmosphere.radii.y; }

// Distance along a unit ray from p (|p| = r) to the sphere of this radius; -1 when missed.
// The far hit when p lies inside, the near one outside.
float raySphere(vec3 p, vec3 d, float radius) {
    float b = dot(p, d);
    float c = dot(p, p) - radius * radius;
    float disc = b * b - c;
    if (disc < 0.0) return -1.0;
    float s = sqrt(disc);
    float tNear = -b - s, tFar = -b + s;
    if (tNear >= 0.0) return tNear;
    return tFar >= 0.0 ? tFar : -1.0;
}

// The part of the ray p + t d inside the atmosphere and above the ground: [t0, t1]; false when
// there is none. Works from outside the atmosphere (a camera in space) too.
bool atmosphereSegment(vec3 p, vec3 d, out float t0, out float t1) {
    float top = atmosphereTop();
    float b = dot(p, d), c = dot(p, p) - top * top, disc = b * b - c;
    if (disc < 0.0) return false;
    float s = sqrt(disc);
    t0 = max(-b - s, 0.0);
    t1 = -b + s;
    if (t1 <= 0.0) return false;
    float bottom = atmosphereBottom();
    float cg = dot(p, p) - bottom * bottom, discG = b * b - cg;
    if (discG >= 0.0) {
        float tg = -b - sqrt(discG);
        if (tg > 0.0) t1 = min(t1, tg);
    }
    return t1 > t0;
}

// Whether the ray p + t d meets the ground (before leaving the atmosphere).
bool hitsGround(vec3 p, vec3 d) {
    float bottom = atmosphereBottom();
    float b = dot(p, d), c = dot(p, p) - bottom * bottom, disc = b * b - c;
    return disc >= 0.0 && -b - sqrt(disc) > 0.0;
}

struct AtmosphereMedium {
    vec3 rayleigh;   // scattering
    float mie;       // scattering
    vec3 extinction;
};

AtmosphereMedium mediumAt(float altitude) {
    AtmosphereMedium m;
    float h = max(altitude, 0.0);
    float rayleighDensity = exp(-h / atmosphere.rayleigh.w);
    float mieDensity = exp(-h / atmosphere.mie.z);
    float ozoneDensity = max(0.0, 1.0 - abs(h - atmosphere.ozoneLayer.x) / atmosphere.ozoneLayer.y);
    m.rayleigh = atmosphere.rayleigh.rgb * rayleighDensity;
    m.mie = atmosphere.mie.x * mieDensity;
    m.extinction = m.rayleigh + vec3(atmosphere.mie.y * mieDensity) + atmosphere.ozone.rgb * ozoneDensity;
    return m;
}

float rayleighPhaseFunction(float c) { return 3.0 / (16.0 * kAtmospherePi) * (1.0 + c * c); }

// Cornette-Shanks, as Hillaire.
float miePhaseFunction(float c, float g) {
    float g2 = g * g;
    float k = 3.0 / (8.0 * kAtmospherePi) * (1.0 - g2) / (2.0 + g2);
    return k * (1.0 + c * c) / pow(max(1.0 + g2 - 2.0 * g * c, 1e-6), 1.5);
}

// Bruneton 2017's parametrisation of the transmittance LUT over (r, mu): uniform in the distance
// to the top between its extremes, and in rho = sqrt(r^2 - bottom^2).
vec2 transmittanceUv(float r, float mu) {
    float bottom = atmosphereBottom(), top = atmosphereTop();
    float h = sqrt(top * top - bottom * bottom);
    float rho = sqrt(max(r * r - bottom * bottom, 0.0));
    float disc = r * r * (mu * mu - 1.0) + top * top;
    float d = max(0.0, -r * mu + sqrt(max(disc, 0.0)));
    float dMin = top - r, dMax = rho + h;
    return vec2((d - dMin) / max(dMax - dMin, 1e-6), rho / h);
}

void transmittanceRMu(vec2 uv, out float r, out float mu) {
    float bottom = atmosphereBottom(), top = atmosphereTop();
    float h = sqrt(top * top - bottom * bottom);
    float rho = h * uv.y;
    r = sqrt(rho * rho + bottom * bottom);
    float dMin = top - r, dMax = rho + h;
    float d = dMin + uv.x * (dMax - dMin);
    mu = d == 0.0 ? 1.0 : clamp((h * h - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
}

// The multiple-scattering LUT over (cos of the sun's zenith angle, altitude).
vec2 multiScatteringUv(float r, float muSun) {
    return vec2(clamp(muSun * 0.5 + 0.5, 0.0, 1.0),
                clamp((r - atmosphereBottom()) / (atmosphereTop() - atmosphereBottom()), 0.0, 1.0));
}

// The sky-view LUT: v = the view's zenith angle, with half the texels above the horizon and
// quadratically more near it; u = sqrt(azimuth from the sun / pi), finer toward the sun.
vec2 skyViewUv(float r, float viewZenith, float azimuthFromSun) {
    float bottom = atmosphereBottom();
    float horizonBelow = acos(clamp(sqrt(max(r * r - bottom * bottom, 0.0)) / r, -1.0, 1.0));
    float zenithHorizon = kAtmospherePi - horizonBelow;
    float v;
    if (viewZenith < zenithHorizon) {
        float x = viewZenith / zenithHorizon;
        v = 0.5 * (1.0 - sqrt(max(1.0 - x, 0.0)));
    } else {
        float x = (viewZenith - zenithHorizon) / max(horizonBelow, 1e-6);
        v = 0.5 + 0.5 * sqrt(clamp(x, 0.0, 1.0));
    }
    return vec2(sqrt(clamp(azimuthFromSun / kAtmospherePi, 0.0, 1.0)), v);
}

void skyViewAngles(vec2 uv, float r, out float viewZenith, out float azimuthFromSun) {
    float bottom = atmosphereBottom();
    float horizonBelow = acos(clamp(sqrt(max(r * r - bottom * bottom, 0.0)) / r, -1.0, 1.0));
    float zenithHorizon = kAtmospherePi - horizonBelow;
    if (uv.y < 0.5) {
        float s = 1.0 - 2.0 * uv.y;
        viewZenith = zenithHorizon * (1.0 - s * s);
    } else {
        float s = 2.0 * uv.y - 1.0;
        viewZenith = zenithHorizon + horizonBelow * s * s;
    }
    azimuthFromSun = uv.x * uv.x * kAtmospherePi;
}

// The camera's position relative to the planet's centre, km: world y = 0 is the ground.
vec3 atmosphereCamera() { return atmosphere.camera.xyz; }
#endif
