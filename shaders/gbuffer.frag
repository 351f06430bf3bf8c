#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gbuffer.glsl"

// constant_id 0..2 and 4..14 are the scene pass's (7: the material model); 3 is the material's maps.
layout(push_constant) uniform Push { DrawPush draw; };
#include "material.glsl"

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out uvec4 outSurface;

// Only materials whose emission is albedo * scale are deferred (ResourceManager::createMaterial),
// so the scale alone is stored.
void main() {
    Surface surface = materialSurface(inNormal, inTangent, inUv);
    float viewDepth = -(frame.view * vec4(inWorldPos, 1.0)).z;
    uvec3 geometry = floatBitsToUint(vec3(octEncode(surface.normal), viewDepth));
    if (kPbr) {
        outAlbedo = vec4(surface.albedo, surface.metallic);
        outSurface = uvec4(geometry, packPbrSurface(surface.roughness, surface.occlusion, draw.material.w));
    } else {
        outAlbedo = vec4(surface.albedo, surface.specularStrength);
        outSurface = uvec4(geometry, packHalf2x16(vec2(surface.shininess, draw.material.w)));
    }
}
