// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_GBUFFER_GLSL
#define PENUMBRA_GBUFFER_GLSL
// G-buffer of the deferred pipeline:
//   0 (RGBA16F): rgb albedo (linear), a = specular strength
//   1 (RGBA32UI): the bits of floats: xy octahedral unit normal, z = view depth (the position is
//                 frame.pixelRay's ray times it; the D32 depth buffer is too coarse far away),
//                 w = shininess and emissive scale as two halves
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
#endif
