#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gbuffer.glsl"

// constant_id 0..2, 4 are the scene pass's (unused here); 3 is the material's texture flag.
layout(constant_id = 3) const bool kTextured = false;

layout(set = 1, binding = 0) uniform sampler2D albedoTexture;
layout(push_constant) uniform Push { DrawPush draw; };

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;

void main() {
    vec3 albedo = draw.baseColor.rgb;
    if (kTextured) albedo *= texture(albedoTexture, inUv).rgb;
    vec3 n = normalize(inNormal);
    if (!gl_FrontFacing) n = -n;
    outAlbedo = vec4(albedo, draw.material.x);
    outNormal = vec4(octEncode(n), draw.material.y, draw.material.w);
    outPosition = vec4(inWorldPos, 1.0);
}
