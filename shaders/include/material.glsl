// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_MATERIAL_GLSL
#define PENUMBRA_MATERIAL_GLSL
#include "brdf.glsl"
// A material's surface at one fragment, from its push constants and maps (scene.frag and
// gbuffer.frag share it, so forward and deferred see the same surface). Needs `draw` (DrawPush)
// and the inputs of scene.vert declared by the including shader.

layout(constant_id = 3) const int kMaps = 0; // PENUMBRA_MAP_* bits
const bool kAlbedoMap = (kMaps & PENUMBRA_MAP_ALBEDO) != 0;
const bool kNormalMap = (kMaps & PENUMBRA_MAP_NORMAL) != 0;
const bool kMetalRoughnessMap = (kMaps & PENUMBRA_MAP_METAL_ROUGHNESS) != 0;
const bool kEmissiveMap = (kMaps & PENUMBRA_MAP_EMISSIVE) != 0;
const bool kOcclusionMap = (kMaps & PENUMBRA_MAP_OCCLUSION) != 0;
const bool kAlphaMask = (kMaps & PENUMBRA_MAP_ALPHA_MASK) != 0;

layout(set = 1, binding = 0) uniform sampler2D albedoTexture;
layout(set = 1, binding = 1) uniform sampler2D normalTexture;
layout(set = 1, binding = 2) uniform sampler2D metalRoughnessTexture;
layout(set = 1, binding = 3) uniform sampler2D emissiveTexture;
layout(set = 1, binding = 4) uniform sampler2D occlusionTexture;

struct Surface {
    vec3 albedo;
    float opacity;
    vec3 normal; // unit, facing the viewer's side of the triangle
    float specularStrength; // Blinn-Phong
    float shininess;        // Blinn-Phong
    float metallic;         // PBR
    float roughness;        // PBR, perceptual
    float occlusion;        // PBR: of ambient light, 1 = none
    vec3 emission;
};

// blinnPhongFromMetalRoughness in Material.cpp.
void blinnPhongFromMetalRoughness(float metallic, float roughness, out float specularStrength, out float shininess) {
    metallic = clamp(metallic, 0.0, 1.0);
    roughness = clamp(roughness, 0.0, 1.0);
    float r = max(roughness, 0.05);
    float r2 = r * r;
    shininess = clamp(2.0 / (r2 * r2) - 2.0, 2.0, 2048.0);
    specularStrength = mix(0.04, 1.0, metallic) * (1.0 - roughness * 0.5);
}

// tangent: xyz world-space tangent, w = handedness (glTF: bitangent = cross(normal, tangent) * w).
Surface materialSurface(vec3 normal, vec4 tangent, vec2 uv) {
    Surface s;
    s.albedo = draw.baseColor.rgb;
    s.opacity = draw.baseColor.a;
    if (kAlbedoMap) {
        vec4 texel = texture(albedoTexture, uv);
        s.albedo *= texel.rgb;
        s.opacity *= texel.a;
    }
    vec3 n = normalize(normal);
    float facing = gl_FrontFacing ? 1.0 : -1.0;
    if (kNormalMap) {
        vec3 t = tangent.xyz - n * dot(n, tangent.xyz);
        float tl = length(t);
        if (tl > 1e-6) {
            t /= tl;
            vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
            vec3 m = texture(normalTexture, uv).xyz * 2.0 - 1.0;
            m.xy *= draw.maps.x;
            vec3 perturbed = t * m.x + b * m.y + n * m.z;
            float pl = length(perturbed);
            if (pl > 1e-6) n = perturbed / pl;
        }
    }
    s.normal = n * facing;
    s.specularStrength = draw.material.x;
    s.shininess = draw.material.y;
    s.metallic = draw.maps.y;
    s.roughness = draw.maps.z;
    if (kMetalRoughnessMap) {
        vec4 mr = texture(metalRoughnessTexture, uv);
        s.metallic *= mr.b;
        s.roughness *= mr.g;
        if (!kPbr) blinnPhongFromMetalRoughness(s.metallic, s.roughness, s.specularStrength, s.shininess);
    }
    // glTF's occlusion texture: 1 + strength (texel.r - 1).
    s.occlusion = draw.maps.w;
    if (kOcclusionMap) s.occlusion *= 1.0 + draw.emissiveColor.w * (texture(occlusionTexture, uv).r - 1.0);
    s.emission = s.albedo * draw.material.w;
    vec3 emitted = draw.emissiveColor.rgb;
    if (kEmissiveMap) emitted *= texture(emissiveTexture, uv).rgb;
    s.emission += emitted;
    return s;
}

// The surface as the lights see it from direction v (unit, toward the viewer).
Shading surfaceShading(Surface s, vec3 v) {
    if (!kPbr) return blinnPhongShading(s.albedo, s.specularStrength, s.shininess);
    return pbrShading(s.albedo, s.metallic, s.roughness, s.occlusion, dot(s.normal, v));
}

// Masked materials: fragments below the cutoff are not drawn (nor written to depth).
void alphaTest(float opacity) {
    if (kAlphaMask && opacity < draw.material.z) discard;
}
#endif
