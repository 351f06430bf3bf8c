// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_LIGHTING_GLSL
#define PENUMBRA_LIGHTING_GLSL
#include "shadow_coord.glsl"
#include "brdf.glsl"
#include "ibl_lookup.glsl"

// Scene-pass options compiled in per pipeline variant (SceneConstants in ResourceManager.h).
layout(constant_id = 1) const int kPcfRadius = 1;
layout(constant_id = 2) const bool kShadows = true;
// PCSS sample counts (SceneConstants::pcss*): compiled in so the loops unroll.
layout(constant_id = 11) const int kPcssBlockerSamples = 8;
layout(constant_id = 12) const int kPcssFilterSamples = 16;

// Interleaved gradient noise (Jimenez 2014) of a shadow-map texel, in [0, 1).
float shadowTexelNoise(vec2 texel) {
    return fract(52.9829189 * fract(dot(texel, vec2(0.06711056, 0.00583715))));
}

// 16-tap Poisson disk over a radius of 2 texels, rotated per shadow-map texel by interleaved
// gradient noise (Jimenez 2014): noise instead of the box filter's banding. The rotation is
// keyed to the map, not the screen, so it does not crawl when the camera moves.
float poissonShadow(vec2 uv, float depth) {
    const vec2 disk[16] = vec2[16](
        vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
        vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
        vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
        vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
        vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
        vec2(0.14383161, -0.14100790));
    float res = 1.0 / frame.shadowParams.z;
    float angle = 6.2831853 * shadowTexelNoise(floor(uv * res));
    mat2 rot = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    float sum = 0.0;
    for (int i = 0; i < 16; ++i) sum += texture(shadowMap, vec3(uv + rot * disk[i] * (2.0 / res), depth));
    return sum / 16.0;
}

// A golden-angle (Vogel) spiral over the unit disc: point i of n lies at radius sqrt((i + 0.5) / n)
// in direction `dir`, and the next point's direction is kGoldenTurn * dir. Even coverage for any
// n, and Jimenez's remedy for the instability of Poisson sets under motion. Turning the direction
// by a matrix costs no sine or cosine per tap.
const mat2 kGoldenTurn = mat2(-0.73736888, 0.67549029, -0.67549029, -0.73736888); // 2.39996 rad

// Bilinearly weighted comparison of the 2x2 texels around uv (a gather): a smooth step where a
// nearest-texel test steps at texel edges.
float bilinearShadow(vec2 uv, float depth, float res) {
    vec4 g = textureGather(shadowMap, uv, depth); // (x0,y1), (x1,y1), (x1,y0), (x0,y0)
    vec2 f = fract(uv * res - 0.5);
    return mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
}

// Light-space depth change per unit of shadow-map uv across the receiver's plane (normal n):
// receiver-plane depth bias (Isidoro 2006) from the normal rather than from screen derivatives,
// which deferred shading and its compute pass do not have. Without it a kernel many texels wide
// finds the receiver itself, tilted toward the sun, among the blockers.
vec2 receiverDepthSlope(vec3 n) {
    mat4 m = frame.lightViewProj;
    // Rows of the projection's linear part: the light's orthonormal axes, each times its scale.
    vec3 rx = vec3(m[0][0], m[1][0], m[2][0]), ry = vec3(m[0][1], m[1][1], m[2][1]),
         rz = vec3(m[0][2], m[1][2], m[2][2]);
    vec3 s = vec3(length(rx), length(ry), length(rz));
    vec3 nl = vec3(dot(rx, n), dot(ry, n), dot(rz, n)) / s;
    // At most the slope shadowCoord() biases for (frame.shadowBias.z).
    float nz = abs(nl.z) < 0.1 ? (nl.z < 0.0 ? -0.1 : 0.1) : nl.z;
    return -2.0 * s.z * nl.xy / (s.xy * nz); // 2: uv spans half of NDC
}

// Percentage-closer soft shadows (Fernando 2005) for the orthographic sun. A caster a light-space
// depth dz above the receiver blurs its edge over a disc of radius dz * frame.shadowSoft.xy (uv),
// the sun's disc seen from the receiver; a disc kernel of that radius over a straight edge gives
// the same visible fraction as the sun's disc does. 1) Blocker search: mean depth of the texels
// nearer to the sun than the receiver's plane within the radius the nearest possible caster (the
// map's near plane) would blur over. 2) That radius for the mean blocker, clamped to
// frame.shadowSoft.zw texels, filtered with rotated bilinear comparison taps.
// scale: xy times the receiver's depth slope, zw times the penumbra per depth (a cascade's
// uv and depth units against the base map's; 1 for the base map).
float pcssShadow(vec2 uv, float depth, vec3 n, vec4 scale) {
    float res = 1.0 / frame.shadowParams.z;
    float turn = 6.2831853 * shadowTexelNoise(floor(uv * res));
    vec2 start = vec2(cos(turn), sin(turn));
    vec2 slope = receiverDepthSlope(n) * scale.xy;
    vec2 soft = frame.shadowSoft.xy * scale.zw;
    float minR = frame.shadowSoft.z / res, maxR = frame.shadowSoft.w / res;
    vec2 search = clamp(soft * depth, vec2(minR), vec2(maxR));
    float blockerSum = 0.0, blockers = 0.0;
    vec2 dir = start;
    for (int i = 0; i < kPcssBlockerSamples; ++i) {
        vec2 o = sqrt((float(i) + 0.5) / float(kPcssBlockerSamples)) * dir * search;
        dir = kGoldenTurn * dir;
        vec4 d = textureGather(shadowMapDepth, uv + o, 0);
        // The gather's texel centres lie within half a texel of uv + o: the plane is taken there.
        vec4 b = vec4(lessThan(d, vec4(depth + dot(slope, o))));
        blockers += b.x + b.y + b.z + b.w;
        blockerSum += dot(b, d);
    }
    if (blockers == 0.0) return 1.0;
    vec2 radius = clamp(soft * max(depth - blockerSum / blockers, 0.0), vec2(minR), vec2(maxR));
    float sum = 0.0;
    dir = start;
    for (int i = 0; i < kPcssFilterSamples; ++i) {
        vec2 o = sqrt((float(i) + 0.5) / float(kPcssFilterSamples)) * dir * radius;
        dir = kGoldenTurn * dir;
        sum += bilinearShadow(uv + o, depth + dot(slope, o), res);
    }
    return sum / float(kPcssFilterSamples);
}

// Fraction of the sun reaching a surface point: 1 lit, 0 shadowed. Percentage-closer filtering
// over a (2r+1)^2 texel footprint with hardware depth comparison, or Poisson / PCSS (kPcfRadius).
// p: shadowCoord() of the point, n: its shading normal.
// The filter at map uv and receiver depth (already biased); pcssScale as pcssShadow's.
float shadowFilter(vec2 uv, float depth, vec3 n, vec4 pcssScale) {
    // Beyond the map's far plane nothing casts onto the point. Outside its sides the sampler's
    // border (depth 1) leaves it lit without a test here.
    if (depth > 1.0) return 1.0;
    vec3 p = vec3(uv, depth);
    const int r = kPcfRadius;
    if (r == 0) return texture(shadowMap, vec3(uv, p.z));
    if (r == PENUMBRA_SHADOW_POISSON) return poissonShadow(uv, p.z);
    if (r == PENUMBRA_SHADOW_PCSS) return pcssShadow(uv, p.z, n, pcssScale);
    // Box PCF over the (2r+1)^2 texels around the one containing uv, four comparisons per
    // textureGather: (r+1)^2 gathers instead of (2r+1)^2 samples (depth formats are not
    // linearly filterable on every device, lavapipe included, so bilinear PCF is not portable).
    float res = 1.0 / frame.shadowParams.z;
    vec2 centre = floor(uv * res);
    float sum = 0.0;
    for (int j = 0; j <= r; ++j) {
        float y0 = centre.y - float(r) + 2.0 * float(j);
        float wy1 = (2 * j + 1 <= 2 * r) ? 1.0 : 0.0; // the last pair may stick out of the box
        for (int i = 0; i <= r; ++i) {
            float x0 = centre.x - float(r) + 2.0 * float(i);
            float wx1 = (2 * i + 1 <= 2 * r) ? 1.0 : 0.0;
            // The gather footprint is texels (x0..x0+1, y0..y0+1); components are
            // (x0,y0+1), (x0+1,y0+1), (x0+1,y0), (x0,y0).
            vec4 g = textureGather(shadowMap, (vec2(x0, y0) + 1.0) / res, p.z);
            sum += dot(g, vec4(wy1, wx1 * wy1, wx1, 1.0));
        }
    }
    return sum / float((2 * r + 1) * (2 * r + 1));
}

float shadowFactorAt(vec3 p, vec3 n) {
    if (!kShadows) return 1.0;
    // Faces turned away from the sun get no direct light whatever the map says.
    if (dot(n, frame.sunDirection.xyz) <= 0.0) return 0.0;
    return shadowFilter(p.xy * 0.5 + 0.5, p.z, n, vec4(1.0));
}

// One of four uniform values by a cascade index: selects, not a dynamically indexed uniform array,
// which lavapipe would load per invocation.
vec4 cascadeValue(vec4 v0, vec4 v1, vec4 v2, vec4 v3, int i) {
    return i == 0 ? v0 : (i == 1 ? v1 : (i == 2 ? v2 : v3));
}

// Cascade i's lookup of a point: shadowCoord()'s normal offset and bias in the cascade's texels.
// base: the point in the base map's light space, offset: the base-space shift of one world unit
// of normal offset toward the sun, tanTheta: the slope factor.
float cascadeLookup(int i, vec3 base, vec3 offset, float tanTheta, vec3 n) {
    vec4 a = cascadeValue(frame.cascadeUv[0], frame.cascadeUv[1], frame.cascadeUv[2], frame.cascadeUv[3], i);
    vec4 z = cascadeValue(frame.cascadeDepth[0], frame.cascadeDepth[1], frame.cascadeDepth[2], frame.cascadeDepth[3], i);
    float normalOffset = cascadeValue(frame.cascadeTexel[0], frame.cascadeTexel[1], frame.cascadeTexel[2],
                                      frame.cascadeTexel[3], i).x;
    vec3 p = base + normalOffset * offset;
    float depth = p.z * z.x + z.y - (z.z + z.w * tanTheta);
    return shadowFilter(p.xy * a.xy + a.zw, depth, n, vec4(z.x / (2.0 * a.xy), 2.0 * a.xy / z.x));
}

// The cascade whose slice holds the point's view depth (split depths in frame.cascadeSplits),
// blended into the next one over the last frame.cascadeInfo.y of its slice; lit beyond the last.
float cascadeShadow(vec3 worldPos, vec3 n) {
    if (!kShadows) return 1.0;
    float d = dot(n, frame.sunDirection.xyz);
    if (d <= 0.0) return 0.0;
    float depth = -(frame.view * vec4(worldPos, 1.0)).z;
    if (depth > frame.cascadeSplits[kCascades - 1]) return 1.0;
    int i = 0;
    for (int k = 0; k < kCascades - 1; ++k) i += depth > frame.cascadeSplits[k] ? 1 : 0;
    float ndl = clamp(d, 0.02, 1.0);
    float tanTheta = min(sqrt(1.0 - ndl * ndl) / ndl, frame.shadowBias.z);
    vec3 base = (frame.lightViewProj * vec4(worldPos, 1.0)).xyz;
    vec3 offset = mat3(frame.lightViewProj) * n;
    float s = cascadeLookup(i, base, offset, tanTheta, n);
    if (i + 1 < kCascades) {
        float end = frame.cascadeSplits[i];
        float start = i == 0 ? frame.cascadeInfo.z : frame.cascadeSplits[i - 1];
        float t = (end - depth) / max(frame.cascadeInfo.y * (end - start), 1e-30);
        if (t < 1.0) s = mix(cascadeLookup(i + 1, base, offset, tanTheta, n), s, t);
    }
    return s;
}

// The sun's shadow at a point: shadowCoord() p (interpolated per vertex) with one map, the
// cascades per fragment with more.
float sunShadow(vec3 p, vec3 worldPos, vec3 n) {
    return kCascades > 1 ? cascadeShadow(worldPos, n) : shadowFactorAt(p, n);
}

float shadowFactor(vec3 worldPos, vec3 n) {
    if (kCascades > 1) return cascadeShadow(worldPos, n);
    return shadowFactorAt(shadowCoord(worldPos, n), n);
}

// Debug view: the shadow map itself stretched over the screen (near = dark, far = bright).
vec3 shadowMapDebug(vec2 fragCoord) {
    vec2 uv = fragCoord / vec2(frame.debug.yz);
    return vec3(pow(textureLod(shadowMapDepth, uv, 0.0).r, 4.0));
}

// What the sky (image-based with kIbl, else a uniform environment of frame.ambientColor) reflects
// toward v.
vec3 skyLight(Shading s, vec3 n, vec3 v) {
    if (kIbl && kPbr)
        return s.ambientDiffuse * iblDiffuse(n) + s.ambientSpecular * iblSpecular(reflect(-v, n), sqrt(s.alpha));
    return frame.ambientColor.rgb * s.ambient;
}

// The sky's light (image-based with kIbl, else a uniform environment of frame.ambientColor) plus
// the shadowed sun, reflected toward v (unit, toward the viewer).
vec3 sunLighting(Shading s, vec3 n, vec3 v, float shadow) {
    vec3 ambient = skyLight(s, n, v);
    if (!kSunLit) return ambient;
    vec3 sun = frame.sunColor.rgb * frame.sunDirection.w;
    return ambient + shadow * sun * reflectedLight(s, n, frame.sunDirection.xyz, v);
}
#endif
