// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_GBUFFER_GLSL
#define PENUMBRA_GBUFFER_GLSL
// G-buffer of the deferred pipeline:
//   0 (RGBA16F): rgb albedo / base colour (linear), a = metallic (PBR) or specular strength
//   1 (RGBA32UI): the bits of floats: xy octahedral unit normal, z = view depth (the position is
//                 frame.pixelRay's ray times it; the D32 depth buffer is too coarse far away),
//                 w = PBR: roughness and occlusion as 8-bit unorms in bits 0..15, the emissive
//                 scale as a half in 16..31; Blinn-Phong: shininess and emissive scale as halves
// with depth from the scene's depth buffer.

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

// Cigolle et al. 2014, "A Survey of Efficient Representations for Independent Unit Vectors".
vec2 octEncode(vec3 n) {
    vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    return n.z <= 0.0 ? (1.0 - abs(p.yx)) * signNotZero(p) : p;
}

vec3 octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * signNotZero(n.xy);
    return normalize(n);
}
uint packPbrSurface(float roughness, float occlusion, float emission) {
    uvec2 unorms = uvec2(round(clamp(vec2(roughness, occlusion), 0.0, 1.0) * 255.0));
    return unorms.x | (unorms.y << 8) | (packHalf2x16(vec2(0.0, emission)) & 0xffff0000u);
}

// x = roughness, y = occlusion, z = emissive scale.
vec3 unpackPbrSurface(uint w) {
    return vec3(float(w & 255u) / 255.0, float((w >> 8) & 255u) / 255.0, unpackHalf2x16(w).y);
}
#endif
