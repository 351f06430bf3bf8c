// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_LIGHTS_GLSL
#define PENUMBRA_LIGHTS_GLSL
// Point and spot lights, their light grid and the one lighting function every pipeline uses.
// Needs common.glsl (frame). Define PENUMBRA_WRITES_GRID before including to write the grid.
#include "brdf.glsl"

// Lights and grid are read as texels: lavapipe (22.3) fetches texels with vector gathers but
// storage-buffer words one invocation at a time, with a branch each (twice the cost of a light).
// A light is four RGBA32F texels, the members of GpuLight in order.
layout(set = 0, binding = 6) uniform samplerBuffer lightTexels;
// The grid: [0 .. cells) = how many lights touch each cell (the true count, also when over
// capacity); then `capacity` light indices per cell. The cull passes write it as a storage buffer.
layout(set = 0, binding = 9) uniform usamplerBuffer gridTexels;
#ifdef PENUMBRA_WRITES_GRID
layout(std430, set = 0, binding = 7) writeonly buffer LightGrid { uint grid[]; };
#endif
layout(std430, set = 0, binding = 8) buffer LightCounters {
    uint overflowCells; // cells whose list did not fit (they fall back to every light)
    uint maxCellCount;
    uint pad0;
    uint pad1;
    uint evaluated[PENUMBRA_EVAL_COUNTERS]; // lights evaluated, summed over pixels (counting variants only)
} counters;

uint lightCount() { return uint(frame.lightInfo.x); }
uint cellCapacity() { return uint(frame.lightInfo.w); }
uint cellLightCount(uint cell) { return texelFetch(gridTexels, int(cell)).r; }
uint cellLight(uint cell, uint k) { return texelFetch(gridTexels, int(uint(frame.gridInfo.x) + cell * cellCapacity() + k)).r; }

GpuLight fetchLight(uint i) {
    int t = int(i) * 4;
    GpuLight light;
    light.positionInvRange2 = texelFetch(lightTexels, t);
    light.color = texelFetch(lightTexels, t + 1);
    light.direction = texelFetch(lightTexels, t + 2);
    light.viewBounds = texelFetch(lightTexels, t + 3);
    return light;
}

// Radiance reflected toward v by one light, with the sun's BRDF (reflectedLight): the windowed
// inverse-square falloff clamp(1 - (d/range)^4, 0, 1)^2 / (d^2 + 1), exactly zero at and beyond the range (so
// culling by range changes nothing), and for spots smoothstep(cosOuter, cosInner, cos angle).
// Written without divisions or branches but one: lavapipe evaluates every path for every pixel,
// and this runs once per light and pixel.
vec3 evalLocalLight(GpuLight light, vec3 p, vec3 n, vec3 v, Shading s) {
    vec3 toLight = light.positionInvRange2.xyz - p;
    float d2 = dot(toLight, toLight);
    float r2 = d2 * light.positionInvRange2.w;
    float window = clamp(1.0 - r2 * r2, 0.0, 1.0); // 0 at and beyond the range
    vec3 l = toLight * inversesqrt(d2);            // NaN at the light's position: rejected below
    float x = clamp(dot(light.direction.xyz, -l) * light.color.w + light.direction.w, 0.0, 1.0);
    float scale = window * window * (x * x * (3.0 - 2.0 * x)) / (d2 + 1.0);
    return light.color.rgb * scale * reflectedLight(s, n, l, v);
}

// Whether light i can add anything at p: within its range (evalLocalLight's falloff is exactly 0
// from there on, by the same product). One texel and a few operations.
bool lightReaches(uint i, vec3 p) {
    vec4 positionInvRange2 = texelFetch(lightTexels, int(i) * 4);
    vec3 toLight = positionInvRange2.xyz - p;
    return dot(toLight, toLight) * positionInvRange2.w < 1.0;
}

// evalLocalLight summed over `count` lights: entry k is light k, or entry k of `cell`'s list when
// fromList. Per 32 entries in two phases: the bits of those that reach p, then the full
// evaluation of those alone. lavapipe runs every path of a branch for every pixel but leaves a
// loop once all its invocations have, so a pixel pays for the most lights reaching one of its
// neighbours, not for every entry. Loops test at their end: lavapipe also runs the body of the
// iteration in which every invocation leaves a loop that tests first.
vec3 sumLocalLights(uint cell, bool fromList, uint count, vec3 p, vec3 n, vec3 v, Shading s) {
    vec3 sum = vec3(0.0);
    uint base = 0u;
    if (count > 0u) do {
        uint chunk = min(count - base, 32u);
        uint reaching = 0u;
        uint j = 0u;
        do {
            if (lightReaches(fromList ? cellLight(cell, base + j) : base + j, p)) reaching |= 1u << j;
        } while (++j < chunk);
        if (reaching != 0u) do {
            uint k = base + uint(findLSB(reaching));
            reaching &= reaching - 1u;
            sum += evalLocalLight(fetchLight(fromList ? cellLight(cell, k) : k), p, n, v, s);
        } while (reaching != 0u);
        base += 32u;
    } while (base < count);
    return sum;
}

// Positive distance in front of the camera.
float viewDepth(vec3 worldPos) { return -(frame.view * vec4(worldPos, 1.0)).z; }

uint clusterSlice(float depth) {
    float s = floor(log(max(depth, frame.clusterInfo.x) / frame.clusterInfo.x) * frame.clusterInfo.z);
    return uint(clamp(s, 0.0, float(frame.gridInfo.y - 1)));
}

// Cell of a pixel (window coordinates) at a view depth in the clustered grid.
uint clusterCell(vec2 fragCoord, float depth) {
    vec2 size = vec2(frame.debug.yz);
    uint x = min(uint(fragCoord.x * float(PENUMBRA_CLUSTERS_X) / size.x), uint(PENUMBRA_CLUSTERS_X - 1));
    uint y = min(uint(fragCoord.y * float(PENUMBRA_CLUSTERS_Y) / size.y), uint(PENUMBRA_CLUSTERS_Y - 1));
    return (clusterSlice(depth) * PENUMBRA_CLUSTERS_Y + y) * PENUMBRA_CLUSTERS_X + x;
}

uint tileCell(vec2 fragCoord) {
    uvec2 t = uvec2(fragCoord) / uint(PENUMBRA_TILE_SIZE);
    return t.y * uint(frame.lightInfo.y) + t.x;
}

// Heat-map colour for a light count: black at 0, then blue, green, yellow, red at 64 and above.
vec3 lightCountColor(uint count) {
    if (count == 0u) return vec3(0.0);
    float x = clamp(log2(float(count)) / 6.0, 0.0, 1.0);
    vec3 c = x < 0.33 ? mix(vec3(0, 0, 1), vec3(0, 1, 0), x / 0.33)
           : x < 0.66 ? mix(vec3(0, 1, 0), vec3(1, 1, 0), (x - 0.33) / 0.33)
                      : mix(vec3(1, 1, 0), vec3(1, 0, 0), (x - 0.66) / 0.34);
    return c * 4.0; // survives tone mapping at exposure 0
}
#endif
