// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_GERSTNER_GLSL
#define PENUMBRA_GERSTNER_GLSL
// The same sum of Gerstner waves as src/core/Gerstner.cpp (the CPU formula the tests use).
// water.waves[i]: x,y = direction, z = amplitude, w = wavenumber; water.phase[i]: x = phase
// rate, y = effective Q.
layout(set = 0, binding = 3) uniform Water { WaterUniforms water; };

vec3 gerstnerPosition(vec2 xz, float t) {
    vec3 p = vec3(xz.x, 0.0, xz.y);
    for (int i = 0; i < water.count.x; ++i) {
        vec4 w = water.waves[i];
        float q = water.phase[i].y;
        float th = w.w * dot(w.xy, xz) + water.phase[i].x * t;
        p.x += q * w.z * w.x * cos(th);
        p.z += q * w.z * w.y * cos(th);
        p.y += w.z * sin(th);
    }
    return p;
}

vec3 gerstnerNormal(vec2 xz, float t) {
    vec3 dx = vec3(1, 0, 0), dz = vec3(0, 0, 1);
    for (int i = 0; i < water.count.x; ++i) {
        vec4 w = water.waves[i];
        float q = water.phase[i].y;
        float th = w.w * dot(w.xy, xz) + water.phase[i].x * t;
        float wa = w.w * w.z, s = sin(th), c = cos(th);
        dx += vec3(-q * wa * w.x * w.x * s, wa * w.x * c, -q * wa * w.x * w.y * s);
        dz += vec3(-q * wa * w.x * w.y * s, wa * w.y * c, -q * wa * w.y * w.y * s);
    }
    return normalize(cross(dz, dx));
}
#endif
