// SPDX-License-Identifier: MIT
#pragma once
// Brute-force image-based lighting from its definitions, to score the engine's GPU IBL against:
// every integral over the sphere is an exact sum over every texel of a cube map, each weighted
// by its exact solid angle, accumulated in double precision. No importance sampling, no
// filtering, nothing ported from the shaders. docs/ibl-reference.md states the equations.
//
// The cube map is the piecewise-constant environment its texels sample: texel (face, i, j)
// stands for the radiance at its centre direction, over its solid angle. An integral is the
// midpoint rule over the texels, exact for a uniform environment; its error otherwise shrinks
// with the texel size, and a lobe narrower than a texel is not resolved (see the roughness
// threshold below).
//
// Conventions (Vulkan, "Cube Map Face Selection"): faces +X, -X, +Y, -Y, +Z, -Z in that order;
// for a direction whose major axis is face f, (sc, tc, ma) are
//   +X: (-z, -y, x)  -X: (+z, -y, x)  +Y: (+x, +z, y)  -Y: (+x, -z, y)  +Z: (+x, -y, z)  -Z: (-x, -y, z)
// and s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 in [0, 1]; texel (i, j) = column
// floor(s * size), row floor(t * size), stored at faces[f][j * size + i]. Its centre is at
// s = (i + 0.5) / size, t = (j + 0.5) / size.
//
// The specular lobe is the engine's (and MetallicRoughness.h's): GGX D with alpha = roughness^2,
// roughness clamped to >= kIblMinRoughness, height-correlated Smith V, Schlick F with f90 = 1.
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace penumbra {

inline constexpr double kIblMinRoughness = 0.045;

struct CubemapF {
    uint32_t size = 0; // texels per face side
    // Linear RGB radiance, faces +X, -X, +Y, -Y, +Z, -Z; texel (i, j) at faces[f][j * size + i].
    std::array<std::vector<glm::vec3>, 6> faces;
};

// A cube map whose texels hold radiance(centre direction of the texel), a unit vector (point
// samples: not the texel's mean).
CubemapF makeCubemap(uint32_t size, const std::function<glm::vec3(glm::dvec3 direction)>& radiance);

// Unit direction through the centre of texel (i, j) of face f (f < 6, i, j < size).
glm::dvec3 cubeTexelDirection(uint32_t face, uint32_t i, uint32_t j, uint32_t size);
// The exact solid angle texel (i, j) subtends (the same on every face); they sum to 4 pi.
double cubeTexelSolidAngle(uint32_t i, uint32_t j, uint32_t size);
// The texel containing direction dir (any length > 0). Ties between major axes go to x, then y,
// then z; s and t on a texel border go to the higher texel, clamped to the face.
// The direction of texel (x, y) of a size x size octahedral map (Cigolle et al. 2014, the engine's
// IBL maps): octDecode(((x, y) + 0.5) / size * 2 - 1), unit.
glm::dvec3 octahedralTexelDirection(uint32_t x, uint32_t y, uint32_t size);

glm::dvec3 sampleCubeNearest(const CubemapF& cube, glm::dvec3 dir);

// Real spherical harmonics for l <= 2 at unit d, in the order (l, m) = (0,0), (1,-1), (1,0),
// (1,1), (2,-2), (2,-1), (2,0), (2,1), (2,2):
//   0.282095, 0.488603 {y, z, x}, 1.092548 {xy, yz}, 0.315392 (3z^2 - 1), 1.092548 xz,
//   0.546274 (x^2 - y^2)   (the constants exact in the code: 1/(2 sqrt(pi)), ...).
std::array<double, 9> sh9Basis(glm::dvec3 d);
// L_lm = sum over texels of L Y_lm(centre) dw, every texel.
std::array<glm::dvec3, 9> projectSh9(const CubemapF& cube);
// Ramamoorthi and Hanrahan 2001: E(n) = sum A_l L_lm Y_lm(n), A_0 = pi, A_1 = 2 pi / 3,
// A_2 = pi / 4. n unit.
glm::dvec3 sh9Irradiance(const std::array<glm::dvec3, 9>& sh, glm::dvec3 n);

// Irradiance E(n) = sum over texels of L(l) max(n.l, 0) dw. n unit. A white Lambertian surface
// reflects E / pi.
glm::dvec3 irradianceBruteForce(const CubemapF& cube, glm::dvec3 n);

// The split sum's prefiltered radiance (Karis 2013, Filament) at reflection direction r with
// n = v = r:  sum L(l) D(h) max(r.l, 0) dw / sum D(h) max(r.l, 0) dw, h = normalize(r + l).
// (Karis's estimator draws h from D(h) n.h and weights L(l) by n.l; with n = v its pdf over l is
// D(h) / 4, so it converges to exactly this ratio.) r unit.
// The sum resolves the lobe only if it spans texels (the lobe's half-maximum width in l is about
// 2.6 alpha radians, a texel about 2 / size at a face centre): below alpha = roughness^2 <
// kIblPrefilterMinAlphaTexels / size it returns sampleCubeNearest(r), the definition's limit as
// the lobe narrows over a piecewise-constant environment. Just above it the normalised sum is a
// weighted mean of the few texels around r, exact in energy but only as sharp as the cube map.
// Near-mirror results are only as good as the cube map's resolution.
inline constexpr double kIblPrefilterMinAlphaTexels = 1.0;
glm::dvec3 prefilteredGgxBruteForce(const CubemapF& cube, glm::dvec3 r, double roughness);

// The integral the split sum approximates: sum over texels of L(l) f(v, l) max(n.l, 0) dw, with
// f = D(h) V(n.l, n.v) F(v.h), h = normalize(v + l):
//   D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2), a = roughness^2,
//   V = 0.5 / (NL sqrt(NV^2 (1 - a^2) + a^2) + NV sqrt(NL^2 (1 - a^2) + a^2)),
//   F = f0 + (1 - f0) (1 - v.h)^5.
// n, v unit; NV = max(n.v, 1e-4) (the engine's clamp). No energy compensation, no diffuse.
// The sum is not normalised, so an unresolved lobe costs energy, not only sharpness: measured
// against ggxSpecularAlbedo under a uniform sky at view cosines 1 and 0.5, up to 6 % off at
// alpha = 1 / size, within 0.2 % from alpha = 2 / size (docs/ibl-reference.md). Below alpha < kIblSpecularMinAlphaTexels / size it
// returns sampleCubeNearest(reflect(-v, n)) * ggxSpecularAlbedo(NV, f0, roughness).
inline constexpr double kIblSpecularMinAlphaTexels = 2.0;
glm::dvec3 specularReflectionBruteForce(const CubemapF& cube, glm::dvec3 n, glm::dvec3 v, glm::dvec3 f0,
                                        double roughness);

// Directional albedo of the same lobe, the integral of f max(n.l, 0) over the hemisphere at view
// cosine nv: what a uniform environment of radiance 1 reflects. A midpoint rule over half
// vectors drawn through the inverse of D (n.h)'s distribution, 512 x 64 points (about 1e-5).
glm::dvec3 ggxSpecularAlbedo(double nv, glm::dvec3 f0, double roughness);

} // namespace penumbra
