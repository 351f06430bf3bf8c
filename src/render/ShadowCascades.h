// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/passes/ShadowPass.h"

#include <array>

namespace penumbra {

inline constexpr int kMaxCascades = 4;

// View depths of the practical split scheme (Zhang et al. 2006): split i of n is
// lambda * near * (far / near)^(i / n) + (1 - lambda) * (near + (far - near) * i / n), so [0] is
// near and [n] far; lambda 1 is logarithmic, 0 uniform. count is clamped to 1..kMaxCascades.
std::array<float, kMaxCascades + 1> cascadeSplits(float nearPlane, float farPlane, int count, float lambda);

// Where cascade `index` of `count` lies in the shadow atlas, in uv: xy its corner, z its side. One
// cascade fills the map; 2..4 take the tiles of a 2x2 atlas in reading order.
glm::vec3 cascadeTile(int index, int count);
// Texels along a side of the atlas for `count` cascades of `resolution` texels each.
uint32_t cascadeAtlasSize(uint32_t resolution, int count);

struct ShadowCascade {
    glm::dmat4 viewProj{1.0};    // world space to the cascade's NDC (its own tile)
    glm::vec4 uv{0.0f};          // the base map's NDC xy to atlas uv: xy scale, zw offset
    glm::vec2 depth{1.0f, 0.0f}; // the base map's depth to the cascade's: scale, offset
    double texelWorld = 1.0;     // world size of one texel
    double depthRange = 1.0;     // world distance from its near to its far plane
    glm::dvec3 centre{0.0};      // bounding sphere of the slice it covers (world)
    double radius = 0.0;
    double halfWidth = 0.0;      // half the tile's world extent across the light
    float sliceNear = 0.0f, sliceFar = 0.0f; // view depths it must cover (its slice and the blend band before it)
};

struct CascadeSet {
    int count = 1;
    std::array<float, kMaxCascades + 1> splits{}; // view depths: [0] near, [i + 1] where cascade i ends
    std::array<ShadowCascade, kMaxCascades> cascades{};
};

// Fits s.cascades cascades (2..4) of `resolution` texels to the slices of the view frustum of
// `view` (world space) between the camera's near plane and s.cascadeDistance (0: the farthest
// corner of the scene's bounds, rounded up to a step of 2^(1/4) so it holds still while the camera
// moves). Each cascade is the bounding sphere of its slice, widened by the blend band of the one
// before it, across the light (its size does not change as the camera turns), grown by
// `marginTexels` so every lookup of a point in the slice (filter, normal offset) stays inside its
// tile; with s.cascadeSnap its centre snaps to whole texels of a grid fixed in the world and its
// depth range to steps of a quarter of a power of two, so a moving camera moves the tile by whole
// texels only. Depth runs from the nearest point of the scene's bounds within the tile's column
// (every caster that can draw into the tile) to the far side of the sphere.
CascadeSet fitCascades(const ShadowPass::LightFit& base, const SceneView& view, const ShadowSettings& s,
                       uint32_t resolution, float marginTexels);

} // namespace penumbra
