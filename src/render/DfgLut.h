// SPDX-License-Identifier: MIT
#pragma once
#include <glm/glm.hpp>

#include <vector>

namespace penumbra {

// The split-sum terms of the GGX specular lobe (Karis 2013) with height-correlated Smith
// visibility: for a view at cosine nv to the normal and a perceptual roughness (alpha =
// roughness^2, at least 0.045 as brdf.glsl), A = integral of (1 - Fc) f cos / F and B = the same
// with Fc, Fc = (1 - V.H)^5, so that the lobe's directional albedo with Schlick's Fresnel is
// f0 A + B, and A + B is that of F = 1 (what energy compensation divides by).
glm::vec2 dfgTerms(float nv, float roughness, int samples);

// size x size texels, texel (i, j) at N.V = i / (size - 1), roughness = j / (size - 1) (the corners
// are exact: a lookup maps x to x (size - 1) / size + 0.5 / size), row-major.
struct DfgLut {
    int size = 0;
    std::vector<glm::vec2> texels;
};
inline constexpr int kDfgLutSize = 32;
inline constexpr int kDfgLutSamples = 512;
DfgLut computeDfgLut(int size = kDfgLutSize, int samples = kDfgLutSamples);

} // namespace penumbra
