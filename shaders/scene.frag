#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "lights.glsl"
#include "sky_luts.glsl"

layout(push_constant) uniform Push { DrawPush draw; };
#include "material.glsl"

layout(constant_id = 0) const int kDebugView = PENUMBRA_DEBUG_NONE;
layout(constant_id = 4) const int kLightMode = PENUMBRA_LIGHTS_NONE;
layout(constant_id = 5) const bool kCountLights = false;

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec3 inShadowCoord;
layout(location = 0) out vec4 outColor;

// Point and spot lights from the list of this fragment's tile or cluster; every light when there
// is no list or the list overflowed its capacity. `evaluated` = lights looked at.
vec3 localLighting(vec3 p, vec3 n, vec3 v, Shading s, out uint evaluated) {
    evaluated = 0u;
    vec3 sum = vec3(0.0);
    if (kLightMode == PENUMBRA_LIGHTS_NONE) return sum;
    if (kLightMode == PENUMBRA_LIGHTS_ALL) {
        evaluated = lightCount();
        return sumLocalLights(0u, false, evaluated, p, n, v, s);
    }
    uint cell = kLightMode == PENUMBRA_LIGHTS_TILES ? tileCell(gl_FragCoord.xy) : clusterCell(gl_FragCoord.xy, viewDepth(p));
    // One loop for both cases: lavapipe runs a loop's first iteration even where no invocation
    // enters it, so a second loop for the overflow case cost as much as one more light everywhere.
    uint listed = cellLightCount(cell);
    bool overflowed = listed > cellCapacity();
    evaluated = overflowed ? lightCount() : listed;
    return sumLocalLights(cell, !overflowed, evaluated, p, n, v, s);
}

void main() {
    Surface surface = materialSurface(inNormal, inTangent, inUv);
    alphaTest(surface.opacity);
    vec3 albedo = surface.albedo;
    vec3 n = surface.normal;
    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPos);
    Shading shading = surfaceShading(surface, v);
    float shadow = sunShadow(inShadowCoord, inWorldPos, n);
    vec3 color = sunLighting(shading, n, v, shadow);
    uint evaluated;
    color += localLighting(inWorldPos, n, v, shading, evaluated);
    color += surface.emission;
    color = withAerialPerspective(color, gl_FragCoord.xy, length(inWorldPos - frame.cameraPosition.xyz) * atmosphere.radii.z);
    if (kCountLights) atomicAdd(counters.evaluated[uint(gl_FragCoord.x) % uint(PENUMBRA_EVAL_COUNTERS)], evaluated);

    const int view = kDebugView;
    if (view == PENUMBRA_DEBUG_NORMALS) color = n * 0.5 + 0.5;
    else if (view == PENUMBRA_DEBUG_ALBEDO) color = albedo;
    else if (view == PENUMBRA_DEBUG_DEPTH) color = vec3(pow(gl_FragCoord.z, 64.0));
    else if (view == PENUMBRA_DEBUG_SHADOW_FACTOR) color = vec3(shadow);
    else if (view >= PENUMBRA_DEBUG_BRDF_DIFFUSE && view <= PENUMBRA_DEBUG_BRDF_GEOMETRY)
        color = brdfTermDebug(view, shading, n, frame.sunDirection.xyz, v);
    else if (view == PENUMBRA_DEBUG_IBL) color = skyLight(shading, n, v);
    else if (view == PENUMBRA_DEBUG_SHADOW_MAP) color = shadowMapDebug(gl_FragCoord.xy);
    else if (view == PENUMBRA_DEBUG_LIGHT_COUNT) {
        uint reaching = 0u;
        if (kLightMode == PENUMBRA_LIGHTS_ALL || kLightMode == PENUMBRA_LIGHTS_NONE) {
            for (uint i = 0u; i < lightCount(); ++i) reaching += lightReaches(i, inWorldPos) ? 1u : 0u;
        } else {
            reaching = evaluated;
        }
        color = lightCountColor(reaching);
    } else if (view == PENUMBRA_DEBUG_LIGHT_SPACE) {
        vec4 ls = frame.lightViewProj * vec4(inWorldPos, 1.0);
        color = vec3(ls.xy * 0.5 + 0.5, ls.z);
    }
    // Alpha matters only to blended materials (BlendMode::Alpha); opaque ones ignore it.
    outColor = vec4(color, surface.opacity);
}
