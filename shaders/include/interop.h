// SPDX-License-Identifier: MIT
// Uniform and push-constant layouts shared by C++ and GLSL (std140 / push-constant std430).
// Only vec4/mat4/ivec4 members, so both sides agree without padding rules.
#ifndef PENUMBRA_INTEROP_H
#define PENUMBRA_INTEROP_H

#ifdef __cplusplus
#include "penumbra/core/Gerstner.h"

#include <glm/glm.hpp>
namespace penumbra::gpu {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#endif

// Debug views (FrameUniforms.debug.x).
#define PENUMBRA_DEBUG_NONE 0
#define PENUMBRA_DEBUG_NORMALS 1
#define PENUMBRA_DEBUG_ALBEDO 2
#define PENUMBRA_DEBUG_DEPTH 3
#define PENUMBRA_DEBUG_SHADOW_FACTOR 4
#define PENUMBRA_DEBUG_LIGHT_SPACE 5
#define PENUMBRA_DEBUG_SHADOW_MAP 6
#define PENUMBRA_DEBUG_LIGHT_COUNT 7
#define PENUMBRA_DEBUG_BRDF_DIFFUSE 8
#define PENUMBRA_DEBUG_BRDF_SPECULAR 9
#define PENUMBRA_DEBUG_BRDF_FRESNEL 10
#define PENUMBRA_DEBUG_BRDF_DISTRIBUTION 11
#define PENUMBRA_DEBUG_BRDF_GEOMETRY 12
#define PENUMBRA_DEBUG_IBL 13

// Shadow filters (shadow.filter, specialization constant 1): 0..3 = box PCF of radius 0..3 texels.
#define PENUMBRA_SHADOW_POISSON 4
#define PENUMBRA_SHADOW_PCSS 5

// How scene fragments find the point and spot lights (specialization constant 4).
// A material's maps, compiled into its pipelines (specialization constant 3 of the scene shaders).
#define PENUMBRA_MAP_ALBEDO 1
#define PENUMBRA_MAP_NORMAL 2
#define PENUMBRA_MAP_METAL_ROUGHNESS 4
#define PENUMBRA_MAP_EMISSIVE 8
#define PENUMBRA_MAP_OCCLUSION 16
#define PENUMBRA_MAP_ALPHA_MASK 32

// Reflection models (specialization constant 7, brdf.glsl).
#define PENUMBRA_MODEL_PBR 0
#define PENUMBRA_MODEL_BLINN_PHONG 1

#define PENUMBRA_LIGHTS_NONE 0      // sun only
#define PENUMBRA_LIGHTS_ALL 1       // every light (forward)
#define PENUMBRA_LIGHTS_TILES 2     // the per-tile lists of the Forward+ cull pass
#define PENUMBRA_LIGHTS_CLUSTERS 3  // the per-cluster lists of the clustered assignment pass

#define PENUMBRA_TILE_SIZE 16
#define PENUMBRA_CLUSTERS_X 16
#define PENUMBRA_CLUSTERS_Y 9
#define PENUMBRA_CLUSTERS_Z 24
// Evaluated-light counters are spread over this many words to keep atomics apart and below 2^32.
#define PENUMBRA_EVAL_COUNTERS 64

// Tone mappers (PostPush.params.y).
#define PENUMBRA_TONEMAP_ACES 0
#define PENUMBRA_TONEMAP_REINHARD 1
#define PENUMBRA_TONEMAP_NONE 2
#define PENUMBRA_TONEMAP_HABLE 3
#define PENUMBRA_TONEMAP_NEUTRAL 4

struct FrameUniforms {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    mat4 invViewProj;
    mat4 lightViewProj;
    vec4 cameraPosition;  // xyz world position, w = time in seconds
    vec4 sunDirection;    // xyz unit vector toward the sun, w = sun intensity
    vec4 sunColor;        // rgb linear colour, w unused
    vec4 ambientColor;    // rgb ambient radiance (already scaled by its intensity), w unused
    vec4 shadowParams;    // x = enabled, y = filter (shadow.filter; both also compiled in as constants), z = 1/resolution, w = normal offset (world)
    vec4 shadowBias;      // x = constant bias, y = slope-scaled bias (both light-space depth), z = max slope factor
    vec4 skyParams;       // x = cos(sun disc angular radius), y = disc radiance scale, z = glow strength, w = glow exponent
    vec4 skyHorizon;      // rgb horizon colour scale times the dusk darkening, w = dusk band strength (0 when the sun is high)
    vec4 skySun;          // xy = unit xz direction of the sun, zw unused
    ivec4 debug;          // x = debug view, y/z = target width/height in pixels
    mat4 invProj;
    ivec4 lightInfo;      // x = point/spot light count, y/z = light grid cells in x/y, w = list capacity per cell
    vec4 clusterInfo;     // x/y = view depths the slices span (the scene's depth range within near..far),
                          // z = depth slices / log(y / x), w unused
    vec4 depthRange;      // x = camera near plane, y = camera far plane
    ivec4 gridInfo;       // x = cells in the light grid (tiles, or clusters over every slice), y = depth slices
    vec4 worldOrigin;     // xyz = world position of the origin of what is drawn (the camera: every position above is camera-relative)
    // The point drawn at pixel (x, y) (window coordinates of its centre, x + 0.5 and y + 0.5) at
    // view depth z is cameraPosition + z * (pixelRay + x * pixelRayDx + y * pixelRayDy): the ray is
    // affine in the pixel for a perspective projection. xyz used, w unused.
    vec4 pixelRay;
    vec4 pixelRayDx;
    vec4 pixelRayDy;
    // PCSS (shadow.filter = pcss): xy = the penumbra's radius in shadow-map uv (x and y) per unit
    // of light-space depth between a caster and its receiver, tan(angularDiameter / 2) times the
    // map's depth range over its width and height in world units; z/w = the least and largest
    // filter radius in texels.
    vec4 shadowSoft;
    // Cascaded shadow maps (shadow.cascades > 1; ShadowCascades.h). Cascade i is a tile of the
    // shadow atlas. Its lookup starts from the base coordinate lightViewProj * (p + normal offset):
    // atlas uv = base xy * cascadeUv[i].xy + cascadeUv[i].zw, its depth = base z * cascadeDepth[i].x
    // + cascadeDepth[i].y, less the receiver bias cascadeDepth[i].z + cascadeDepth[i].w * tan(angle
    // to the sun). cascadeTexel[i].x = normal offset (world), y = world size of one texel.
    // cascadeViewProj[i] draws the casters of cascade i (camera-relative, NDC of its own tile).
    mat4 cascadeViewProj[4];
    vec4 cascadeUv[4];
    vec4 cascadeDepth[4];
    vec4 cascadeTexel[4];
    vec4 cascadeSplits;   // view depth each cascade ends at (the last: nothing beyond is shadowed)
    vec4 cascadeInfo;     // x = cascades, y = blend band (share of a slice's depth range), z = camera near plane
};

// A point or spot light in world space, with what its shading needs precomputed (LightBuffers).
// The spot factor is smoothstep's argument clamp(dot(direction, -l) * color.w + direction.w, 0, 1):
// (c - cosOuter) / (cosInner - cosOuter) for a spot, a steep step at cosOuter for a spot with
// cosInner <= cosOuter, and 1 (scale 0, offset 1) for a point light.
struct GpuLight {
    vec4 positionInvRange2; // xyz position, w = 1 / range^2 (no light at or beyond the range; +inf: none at all)
    vec4 color;             // rgb radiance scale (colour * intensity; 0 for a light of range <= 0), w = spot scale
    vec4 direction;         // xyz unit cone axis, w = spot offset
    vec4 viewBounds;        // view-space bounding sphere of what it reaches (xyz centre, w radius; <= 0: nothing), for culling
};

#define PENUMBRA_MAX_WAVES 64

struct WaterUniforms {
    vec4 waves[PENUMBRA_MAX_WAVES]; // xy = direction, z = amplitude, w = wavenumber (2 pi / wavelength)
    vec4 phase[PENUMBRA_MAX_WAVES]; // x = phase rate (speed * wavenumber), y = effective steepness Q
    ivec4 count;                    // x = active waves
    vec4 deepColor;                 // rgb, w = Fresnel F0
    vec4 shallowColor;              // rgb, w = sun highlight shininess
};

struct DrawPush {
    mat4 model;
    vec4 baseColor;       // rgb albedo (linear), a = opacity
    vec4 material;        // x = specular strength, y = shininess, z = alpha cutoff (masked materials), w = emissive scale
    vec4 maps;            // x = normal map scale, y = metallic, z = perceptual roughness (both times the
                          // metal-roughness map's), w = occlusion
    vec4 emissiveColor;   // rgb emitted radiance, times the emissive texture when there is one;
                          // w = occlusion texture strength (shadow passes: the cascade drawn)
};

// The atmosphere (Hillaire 2020) in km: RenderSettings::atmosphere as the LUT shaders read it.
struct AtmosphereUniforms {
    vec4 radii;          // x = bottom (ground), y = top radius (km), z = km per world unit
    vec4 rayleigh;       // rgb scattering at the ground (1/km), w = scale height (km)
    vec4 mie;            // x = scattering, y = extinction at the ground (1/km), z = scale height (km), w = anisotropy g
    vec4 ozone;          // rgb absorption at the layer's peak (1/km)
    vec4 ozoneLayer;     // x = peak altitude, y = half width of the tent (km)
    vec4 groundAlbedo;   // rgb
    vec4 camera;         // xyz = the camera relative to the planet's centre (km)
    vec4 sunIlluminance; // rgb = the sun's illuminance above the atmosphere (the sun's radiance scale times pi), w = angular radius (rad)
    vec4 aerial;         // x = depth range of the aerial-perspective froxels (km), y = their slices
};

// Automatic exposure: bins of the log-luminance histogram; the state buffer (std430) is
// { vec4 values; uvec4 counts; uint bins[BINS]; uint lastBins[BINS]; } (AutoExposureEffect.h).
#define PENUMBRA_EXPOSURE_BINS 128

struct ExposureHistogramPush {
    vec4 params; // x = cd/m^2 per HDR unit, y = the histogram's least EV100, z = bins per EV
    ivec4 size;  // xy = the HDR image's size, z = pixels between samples in x and y
};

struct ExposureAdaptPush {
    vec4 window;  // x, y = low and high percentile as fractions, z, w = least and largest EV100
    vec4 speed;   // x = rate toward brighter, y = toward darker (1/s), z = seconds since the last frame, w = compensation EV
    vec4 units;   // x = cd/m^2 per HDR unit, y = the histogram's least EV100, z = bins per EV, w = 1: jump to the target
    vec4 fallback; // x = EV100 kept while no frame has given a finite pixel (the physical camera's)
};

struct PostPush {
    vec4 params;          // x = exposure multiplier (manual and physical; auto reads the state buffer), y = tone mapper, z = white point (Reinhard, Hable), w = debug NaN view
    vec4 grading;         // x = hue shift (turns), y = saturation scale, z = value scale, w = 1 if grading is on
};

#ifdef __cplusplus
} // namespace penumbra::gpu
static_assert(sizeof(penumbra::gpu::FrameUniforms) == 6 * 64 + 9 * 16 + 10 * 16 + 4 * 64 + 14 * 16);
static_assert(sizeof(penumbra::gpu::GpuLight) == 64);
static_assert(sizeof(penumbra::gpu::DrawPush) == 128); // the smallest maxPushConstantsSize Vulkan allows
static_assert(sizeof(penumbra::gpu::WaterUniforms) == 2 * 64 * 16 + 3 * 16);
static_assert(PENUMBRA_MAX_WAVES == penumbra::kMaxGerstnerWaves);
static_assert(sizeof(penumbra::gpu::PostPush) == 32);
static_assert(sizeof(penumbra::gpu::ExposureAdaptPush) == 64);
static_assert(sizeof(penumbra::gpu::AtmosphereUniforms) == 9 * 16);
#endif

#endif
