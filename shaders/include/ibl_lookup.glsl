// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_IBL_LOOKUP_GLSL
#define PENUMBRA_IBL_LOOKUP_GLSL
// The sky's image-based lighting as the scene shades with it (IblPass builds both cubes).
layout(constant_id = 13) const bool kIbl = false;
layout(set = 0, binding = 16) uniform samplerCube iblIrradianceCube;  // E / pi from SH9
layout(set = 0, binding = 17) uniform samplerCube iblPrefilteredCube; // GGX-prefiltered, roughness = mip / (mips - 1)

// What a white Lambertian surface facing n reflects of the sky.
vec3 iblDiffuse(vec3 n) { return textureLod(iblIrradianceCube, n, 0.0).rgb; }

// The split sum's prefiltered radiance along the reflection r for a perceptual roughness.
vec3 iblSpecular(vec3 r, float roughness) {
    float mips = float(textureQueryLevels(iblPrefilteredCube));
    return textureLod(iblPrefilteredCube, r, clamp(roughness, 0.0, 1.0) * (mips - 1.0)).rgb;
}
#endif
