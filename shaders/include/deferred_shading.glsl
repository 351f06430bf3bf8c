// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_DEFERRED_SHADING_GLSL
#define PENUMBRA_DEFERRED_SHADING_GLSL
// Deferred shading of one pixel from the G-buffer with the lights of its Forward+ tile (all of
// them when the tile's list overflowed): what deferred.comp and deferred.frag both run, so the
// raster and compute passes give the same image. Needs common.glsl, lighting.glsl, lights.glsl,
// gbuffer.glsl.
#include "sky_luts.glsl"

layout(constant_id = 0) const int kDebugView = PENUMBRA_DEBUG_NONE;
// PENUMBRA_LIGHTS_TILES: the Forward+ tile lists; ALL: every light, no lists (few lights).
layout(constant_id = 4) const int kLightMode = PENUMBRA_LIGHTS_TILES;
layout(constant_id = 5) const bool kCountLights = false;
layout(set = 1, binding = 0) uniform sampler2D sceneDepth;
layout(set = 1, binding = 1) uniform sampler2D gbufferAlbedo;
layout(set = 1, binding = 2) uniform usampler2D gbufferSurface;

// Radiance of pixel px; alpha 0 where nothing was drawn (the sky pass fills those).
vec4 shadeDeferred(ivec2 px) {
    float depth = texelFetch(sceneDepth, px, 0).r;
    if (depth >= 1.0) return vec4(0.0);
    vec4 g0 = texelFetch(gbufferAlbedo, px, 0);
    uvec4 g1 = texelFetch(gbufferSurface, px, 0);
    vec3 albedo = g0.rgb;
    vec3 n = octDecode(uintBitsToFloat(g1.xy));
    vec2 fragCoord = vec2(px) + 0.5;
    vec3 ray = frame.pixelRay.xyz + float(px.x) * frame.pixelRayDx.xyz + float(px.y) * frame.pixelRayDy.xyz;
    vec3 p = frame.cameraPosition.xyz + uintBitsToFloat(g1.z) * ray;
    vec3 v = normalize(frame.cameraPosition.xyz - p);
    Shading shading;
    float emission;
    if (kPbr) {
        vec3 surface = unpackPbrSurface(g1.w);
        shading = pbrShading(albedo, g0.a, surface.x, surface.y, dot(n, v));
        emission = surface.z;
    } else {
        vec2 shininessEmission = unpackHalf2x16(g1.w);
        shading = blinnPhongShading(albedo, g0.a, shininessEmission.x);
        emission = shininessEmission.y;
    }
    float shadow = shadowFactor(p, n);
    vec3 color = sunLighting(shading, n, v, shadow);
    // One loop for a list and its overflow (every light): lavapipe runs a loop's first iteration
    // even where no invocation enters it, so a second loop cost as much as one more light.
    bool tiled = kLightMode == PENUMBRA_LIGHTS_TILES;
    uint cell = tiled ? tileCell(fragCoord) : 0u;
    uint listed = tiled ? cellLightCount(cell) : 0u;
    bool overflowed = !tiled || listed > cellCapacity();
    uint evaluated = kLightMode == PENUMBRA_LIGHTS_NONE ? 0u : overflowed ? lightCount() : listed;
    color += sumLocalLights(cell, !overflowed, evaluated, p, n, v, shading);
    color += albedo * emission;
    color = withAerialPerspective(color, fragCoord, length(p - frame.cameraPosition.xyz) * atmosphere.radii.z);
    if (kCountLights) atomicAdd(counters.evaluated[uint(px.x) % uint(PENUMBRA_EVAL_COUNTERS)], evaluated);

    const int view = kDebugView;
    if (view == PENUMBRA_DEBUG_NORMALS) color = n * 0.5 + 0.5;
    else if (view == PENUMBRA_DEBUG_ALBEDO) color = albedo;
    else if (view == PENUMBRA_DEBUG_DEPTH) color = vec3(pow(depth, 64.0));
    else if (view == PENUMBRA_DEBUG_SHADOW_FACTOR) color = vec3(shadow);
    else if (view >= PENUMBRA_DEBUG_BRDF_DIFFUSE && view <= PENUMBRA_DEBUG_BRDF_GEOMETRY)
        color = brdfTermDebug(view, shading, n, frame.sunDirection.xyz, v);
    else if (view == PENUMBRA_DEBUG_IBL) color = skyLight(shading, n, v);
    else if (view == PENUMBRA_DEBUG_SHADOW_MAP) color = shadowMapDebug(fragCoord);
    else if (view == PENUMBRA_DEBUG_LIGHT_COUNT) color = lightCountColor(evaluated);
    else if (view == PENUMBRA_DEBUG_LIGHT_SPACE) {
        vec4 ls = frame.lightViewProj * vec4(p, 1.0);
        color = vec3(ls.xy * 0.5 + 0.5, ls.z);
    }
    return vec4(color, 1.0);
}
#endif
