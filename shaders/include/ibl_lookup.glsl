// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_IBL_LOOKUP_GLSL
#define PENUMBRA_IBL_LOOKUP_GLSL
// The sky's image-based lighting as the scene shades with it (IblPass builds both maps). Both are
// octahedral 2D maps (Cigolle et al. 2014, gbuffer.glsl's encoding): on lavapipe a cube-map fetch
// costs several times a 2D one, and these run on every pixel.
#include "gbuffer.glsl"
layout(constant_id = 13) const bool kIbl = false;
layout(set = 0, binding = 16) uniform sampler2D iblIrradianceMap;  // E / pi from SH9
layout(set = 0, binding = 17) uniform sampler2D iblPrefilteredMap; // GGX-prefiltered, roughness = mip / (mips - 1)

vec2 octahedralUv(vec3 d) { return octEncode(d) * 0.5 + 0.5; }

// What a white Lambertian surface facing n reflects of the sky.
vec3 iblDiffuse(vec3 n) { return textureLod(iblIrradianceMap, octahedralUv(n), 0.0).rgb; }

// The split sum's prefiltered radiance along the reflection r for a perceptual roughness.
vec3 iblSpecular(vec3 r, float roughness) {
    float mips = float(textureQueryLevels(iblPrefilteredMap));
    return textureLod(iblPrefilteredMap, octahedralUv(r), clamp(roughness, 0.0, 1.0) * (mips - 1.0)).rgb;
}
#endif
