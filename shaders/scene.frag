#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"

layout(constant_id = 0) const int kDebugView = PENUMBRA_DEBUG_NONE;
layout(constant_id = 3) const bool kTextured = false;

layout(set = 1, binding = 0) uniform sampler2D albedoTexture;
layout(push_constant) uniform Push { DrawPush draw; };

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 albedo = draw.baseColor.rgb;
    float opacity = draw.baseColor.a;
    if (kTextured) {
        vec4 texel = texture(albedoTexture, inUv);
        albedo *= texel.rgb;
        opacity *= texel.a;
    }
    vec3 n = normalize(inNormal);
    if (!gl_FrontFacing) n = -n;
    float shadow = shadowFactor(inWorldPos, n);
    vec3 color = blinnPhong(n, frame.sunDirection.xyz, normalize(frame.cameraPosition.xyz - inWorldPos), albedo,
                            draw.material.x, draw.material.y, shadow);
    color += albedo * draw.material.w;

    const int view = kDebugView;
    if (view == PENUMBRA_DEBUG_NORMALS) color = n * 0.5 + 0.5;
    else if (view == PENUMBRA_DEBUG_ALBEDO) color = albedo;
    else if (view == PENUMBRA_DEBUG_DEPTH) color = vec3(pow(gl_FragCoord.z, 64.0));
    else if (view == PENUMBRA_DEBUG_SHADOW_FACTOR) color = vec3(shadow);
    else if (view == PENUMBRA_DEBUG_SHADOW_MAP) color = shadowMapDebug();
    else if (view == PENUMBRA_DEBUG_LIGHT_SPACE) {
        vec4 ls = frame.lightViewProj * vec4(inWorldPos, 1.0);
        color = vec3(ls.xy * 0.5 + 0.5, ls.z);
    }
    // Alpha matters only to blended materials (BlendMode::Alpha); opaque ones ignore it.
    outColor = vec4(color, opacity);
}
