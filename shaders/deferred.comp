#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "lights.glsl"
#include "culling.glsl"
#include "tile_bounds.glsl"
#include "gbuffer.glsl"
// Deferred lighting (tiled, after Andersson 2009): one group per 16x16 tile bounds the tile by
// the G-buffer's depth, lists the lights touching it in shared memory, then shades each pixel
// with the same functions as scene.frag. Pixels with nothing drawn are cleared for the sky.

layout(constant_id = 0) const int kDebugView = PENUMBRA_DEBUG_NONE;
layout(constant_id = 5) const bool kCountLights = false;
layout(local_size_x = PENUMBRA_TILE_SIZE, local_size_y = PENUMBRA_TILE_SIZE) in;
layout(set = 1, binding = 0) uniform sampler2D sceneDepth;
layout(set = 1, binding = 1) uniform sampler2D gbufferAlbedo;
layout(set = 1, binding = 2) uniform sampler2D gbufferNormal;
layout(set = 1, binding = 3, rgba16f) uniform writeonly image2D hdrOut;

#define kSharedLights 1024u
shared uint sList[kSharedLights];

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(px, frame.debug.yz));
    float depth = inside ? texelFetch(sceneDepth, px, 0).r : 1.0;
    vec3 lo, hi;
    bool any = tileBounds(depth, inside, lo, hi);
    if (any) {
        for (uint i = gl_LocalInvocationIndex; i < lightCount(); i += uint(PENUMBRA_TILE_SIZE * PENUMBRA_TILE_SIZE)) {
            if (!lightTouchesBox(lights[i], lo, hi)) continue;
            uint k = atomicAdd(sTileLights, 1u);
            if (k < kSharedLights) sList[k] = i;
        }
    }
    barrier();
    uint listed = sTileLights;
    if (gl_LocalInvocationIndex == 0u && listed > kSharedLights) atomicAdd(counters.overflowCells, 1u);
    if (!inside) return;
    if (depth >= 1.0) {
        imageStore(hdrOut, px, vec4(0.0));
        return;
    }
    vec4 g0 = texelFetch(gbufferAlbedo, px, 0);
    vec4 g1 = texelFetch(gbufferNormal, px, 0);
    vec3 albedo = g0.rgb;
    vec3 n = octDecode(g1.xy);
    vec2 ndc = (vec2(px) + 0.5) / vec2(frame.debug.yz) * 2.0 - 1.0;
    vec4 w = frame.invViewProj * vec4(ndc, depth, 1.0);
    vec3 p = w.xyz / w.w;
    vec3 v = normalize(frame.cameraPosition.xyz - p);
    float shadow = shadowFactor(p, n);
    vec3 color = blinnPhong(n, frame.sunDirection.xyz, v, albedo, g0.a, g1.z, shadow);
    uint evaluated;
    if (listed <= kSharedLights) {
        for (uint k = 0u; k < listed; ++k) color += evalLocalLight(lights[sList[k]], p, n, v, albedo, g0.a, g1.z);
        evaluated = listed;
    } else {
        for (uint i = 0u; i < lightCount(); ++i) color += evalLocalLight(lights[i], p, n, v, albedo, g0.a, g1.z);
        evaluated = lightCount();
    }
    color += albedo * g1.w;
    if (kCountLights) atomicAdd(counters.evaluated[uint(px.x) % uint(PENUMBRA_EVAL_COUNTERS)], evaluated);

    const int view = kDebugView;
    if (view == PENUMBRA_DEBUG_NORMALS) color = n * 0.5 + 0.5;
    else if (view == PENUMBRA_DEBUG_ALBEDO) color = albedo;
    else if (view == PENUMBRA_DEBUG_DEPTH) color = vec3(pow(depth, 64.0));
    else if (view == PENUMBRA_DEBUG_SHADOW_FACTOR) color = vec3(shadow);
    else if (view == PENUMBRA_DEBUG_SHADOW_MAP) color = shadowMapDebug(vec2(px) + 0.5);
    else if (view == PENUMBRA_DEBUG_LIGHT_COUNT) color = lightCountColor(evaluated);
    else if (view == PENUMBRA_DEBUG_LIGHT_SPACE) {
        vec4 ls = frame.lightViewProj * vec4(p, 1.0);
        color = vec3(ls.xy * 0.5 + 0.5, ls.z);
    }
    imageStore(hdrOut, px, vec4(color, 1.0));
}
