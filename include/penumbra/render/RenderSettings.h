// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Gerstner.h"

#include <glm/glm.hpp>

#include <cmath>

namespace penumbra {

enum class ToneMapper : int { Aces = 0, Reinhard = 1, None = 2, Hable = 3, Neutral = 4 };
// Brdf*: one term of the sun's reflection (PBR; brdf.glsl's brdfTermDebug); Ibl: the sky's light alone.
enum class DebugView : int {
    None = 0, Normals, Albedo, Depth, ShadowFactor, LightSpace, ShadowMap, LightCount,
    BrdfDiffuse, BrdfSpecular, BrdfFresnel, BrdfDistribution, BrdfGeometry, Ibl
};
// How point and spot lights are gathered; every one evaluates the same lighting function.
enum class LightPipeline : int { Auto = 0, Forward, ForwardPlus, Deferred, Clustered };
const char* lightPipelineName(LightPipeline p);

// The reflection model of every surface (brdf.glsl).
enum class ShadingModel : int { Pbr = 0, BlinnPhong = 1 };

struct MaterialSettings {
    int model = static_cast<int>(ShadingModel::Pbr);
    // Scale the GGX lobe so rough metals keep the energy single scattering loses.
    bool energyCompensation = true;
};

struct SunSettings {
    float azimuthDeg = 120.0f;  // 0 = toward +Z, 90 = toward +X
    float elevationDeg = 40.0f; // above the horizon; negative = below
    glm::vec3 color{1.0f, 0.95f, 0.88f};
    float intensity = 1.6f;
    glm::vec3 ambientColor{0.55f, 0.65f, 0.85f};
    float ambientIntensity = 0.3f;
    // The sun's disc as seen from the ground (0.53 degrees for the real sun); the path-traced
    // reference's penumbrae follow it, 0 gives a point sun with hard shadows.
    float angularDiameterDeg = 0.53f;
};

struct ShadowSettings {
    bool enabled = true;
    bool cacheStatic = true; // keep the map while the sun and the casters do not move
    // Leave out casters whose shadow cannot reach the camera's view (the image is the same). The
    // map then holds only what the view needs, so with cacheStatic a camera move that changes the
    // caster set re-renders it.
    bool casterCulling = true;
    // 2048 texels over the default scene's ~30-unit bounds is ~1.5 cm a texel: crisp contact
    // shadows at 16 MiB of D32; larger buys nothing visible there.
    int resolution = 2048;
    // 0 = hard, 1 = 3x3, 2 = 5x5, 3 = 7x7, 4 = rotated 16-tap Poisson disk, 5 = PCSS (contact-hardening:
    // a blocker search, then a filter as wide as the penumbra sun.angularDiameter casts from there).
    int pcfRadius = 1;
    // PCSS: depth gathers (4 texels each) of the blocker search, bilinear comparison taps of the
    // filter, and the filter's radius bounds in texels: the least keeps contact shadows from
    // aliasing, the most bounds the cost (and the blocker search's reach).
    int pcssBlockerSamples = 8;
    int pcssFilterSamples = 16;
    float pcssMinRadius = 1.0f;
    float pcssMaxRadius = 16.0f;
    // Biases are in shadow-map texels (one texel's world footprint), so they mean the same at
    // every resolution and scene size.
    float constantBias = 1.0f;   // depth offset of the receiver
    float slopeBias = 1.5f;      // extra depth offset times tan(angle between normal and sun)
    float normalOffset = 0.75f;  // receiver moved along its normal before the lookup
    // Cascaded shadow maps: 1 = one map fitted to the whole scene (today's), 2..4 = cascades fitted
    // to slices of the view frustum, each `resolution` texels square, tiled in one depth atlas.
    int cascades = 1;
    // Split scheme: lambda blends logarithmic (1) and uniform (0) split depths (Zhang 2006).
    float cascadeLambda = 0.75f;
    // Share of each slice's depth range over which it blends into the next cascade (0: a hard seam).
    float cascadeBlend = 0.1f;
    // Snap each cascade to whole texels of a grid fixed in the world: no shimmer as the camera moves.
    bool cascadeSnap = true;
    // View depth the last cascade ends at; 0 = the farthest of the scene's bounds (within the far plane).
    float cascadeDistance = 0.0f;
};

// How the post chain's exposure is found (PhysicalCamera.h): manual = 2^post.exposure;
// physical = the camera's aperture, shutter time and ISO (EV100), post.exposure as compensation;
// auto = EV100 from the frame's luminance histogram (AutoExposureSettings), adapted over time.
enum class ExposureMode : int { Manual = 0, Physical = 1, Auto = 2 };

// A physical camera (Lagarde and de Rousiers 2014, Filament): EV100 = log2(N^2 / t * 100 / S).
struct CameraExposureSettings {
    int mode = static_cast<int>(ExposureMode::Manual); // today's images: 2^post.exposure
    float aperture = 16.0f;           // f-number N
    float shutterTime = 1.0f / 125.0f; // seconds
    float iso = 100.0f;               // sensitivity S
};

// Automatic exposure: a log-luminance histogram of the HDR image (bins over EV100
// [histogramMinEv, histogramMaxEv]), the mean EV100 of the pixels between two percentiles of it,
// clamped to [minEv, maxEv], approached exponentially (rate per second: faster brightening the
// image than darkening it, as eyes do). post.exposure is its compensation.
struct AutoExposureSettings {
    bool enabled = false;        // the same as camera.exposureMode=auto
    float lowPercent = 10.0f;    // pixels darker than this percentile are left out
    float highPercent = 90.0f;   // pixels brighter than this percentile are left out
    float minEv = -6.0f;         // EV100 bounds of the adapted exposure
    float maxEv = 22.0f;
    float speedUp = 3.0f;        // 1/s, toward a brighter scene (exposure falls)
    float speedDown = 1.0f;      // 1/s, toward a darker scene (exposure rises)
    // The histogram reads every histogramStride-th pixel in x and y (1: all of them; 2 costs a
    // quarter of that: 9 against 35 ms at 1280x720 on lavapipe).
    int histogramStride = 2;
    float histogramMinEv = -8.0f;
    float histogramMaxEv = 24.0f;
};

struct PostSettings {
    float exposureEv = 0.0f; // manual: the exposure in EV; physical and auto: compensation
    int toneMapper = static_cast<int>(ToneMapper::Aces);
    float whitePoint = 4.0f; // extended Reinhard and Hable: the input that maps to white
    bool nanView = false;
    // HSV grading after tone mapping.
    float hueShiftDeg = 0.0f;
    float saturation = 1.0f;
    float value = 1.0f;
};

enum class SkyModel : int { Physical = 0, Gradient = 1 };

// Hillaire 2020's atmosphere; defaults from the paper (Earth). Coefficients per megametre
// (1e-6 / m), lengths in km.
struct AtmosphereSettings {
    float planetRadiusKm = 6360.0f;
    float heightKm = 100.0f; // of the atmosphere above the ground
    glm::vec3 rayleighScattering{5.802f, 13.558f, 33.1f};
    float rayleighScaleHeightKm = 8.0f;
    float mieScattering = 3.996f;
    float mieAbsorption = 0.444f;
    float mieScaleHeightKm = 1.2f;
    float mieAnisotropy = 0.8f;
    glm::vec3 ozoneAbsorption{0.650f, 1.881f, 0.085f};
    float ozonePeakKm = 25.0f;
    float ozoneHalfWidthKm = 15.0f;
    glm::vec3 groundAlbedo{0.3f};
    float metresPerUnit = 1.0f; // world units in metres (world y = 0 is the ground)
    // LUT sizes (the paper's) and ray-march steps.
    int transmittanceWidth = 256, transmittanceHeight = 64;
    int multiScatteringSize = 32;
    int skyViewWidth = 192, skyViewHeight = 108;
    int aerialSize = 32, aerialSlices = 32;
    float aerialRangeKm = 32.0f;
    int transmittanceSteps = 40;
    int skyViewSteps = 30;
    // 0 auto: on when the scene reaches farther than 1 km from the camera; 1 on; 2 off.
    int aerialPerspective = 0;
    bool fp16 = true; // LUT precision (false: RGBA32F)
    bool alwaysUpdate = false; // recompute every LUT every frame (benchmarks: their full cost)
};

// Image-based lighting from the sky (PBR): the sky's cube, its SH9 irradiance, a GGX-prefiltered
// mip chain; it replaces the constant ambient light.
struct IblSettings {
    bool enabled = true;
    int environmentSize = 64; // the sky's cube (with mips for filtered importance sampling)
    int specularSize = 64;    // the prefiltered cube's mip 0 (up to 6 mips: roughness 0, 0.2, .. 1)
    int irradianceSize = 8;   // the irradiance cube made from the 9 coefficients
    int samples = 64;         // GGX samples per prefiltered texel
    bool rebuildAtOnce = false; // every step in the frame the sky changed (else one step a frame)
    bool alwaysUpdate = false;  // rebuild every frame (benchmarks: the full cost)
};

struct SkySettings {
    bool enabled = true;
    int model = static_cast<int>(SkyModel::Physical);
    float sunDiscDegrees = 0.8f; // angular radius of the disc (the real sun is 0.27)
    float sunDiscScale = 20.0f;  // disc radiance relative to the sun's colour * intensity
    float glowStrength = 2.0f;
    float glowExponent = 24.0f;
};

struct LightingSettings {
    int pipeline = static_cast<int>(LightPipeline::Auto); // auto: chosen per light count from the device profile
    // Deferred lighting as 0 = a compute dispatch, 1 = a fullscreen fragment pass (the default: its
    // depth test skips the sky's pixels; on lavapipe 18 against 25-30 ms at 6 lights, 1280x720).
    int deferredShading = 1;
};

// The `lights` demo scene.
struct LightsSceneSettings {
    int count = 256;      // animated point and spot lights
    bool animate = true;
};

// Every value the editor and `--set` can change. Plain data; the ParameterRegistry binds keys to it.
struct RenderSettings {
    SunSettings sun;
    MaterialSettings material;
    ShadowSettings shadow;
    PostSettings post;
    CameraExposureSettings camera;
    AutoExposureSettings exposure;
    SkySettings sky;
    AtmosphereSettings atmosphere;
    IblSettings ibl;
    WaterSettings water;
    LightingSettings lighting;
    LightsSceneSettings lights;
    // Pick the cheapest shadow settings that meet the scene's accuracy budget on this device,
    // from the quality profile (resources/profiles/quality.json, `--bench quality --save-profile`).
    bool qualityAuto = false;
    // Skip the scene's draws whose bounds lie outside the camera's frustum (the image is the same).
    bool frustumCulling = true;
    // One instanced draw for the items that share mesh and material (the image is the same).
    bool instancing = true;
    int debugView = static_cast<int>(DebugView::None);
    bool vsync = true;
};

// Unit vector pointing toward the sun.
inline glm::vec3 sunDirection(const SunSettings& s) {
    const float az = glm::radians(s.azimuthDeg), el = glm::radians(s.elevationDeg);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

} // namespace penumbra
