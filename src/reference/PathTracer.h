// SPDX-License-Identifier: MIT
#pragma once
// Path-traced ground truth of a ReferenceScene: unidirectional paths with next-event estimation
// and multiple importance sampling (power heuristic), Embree for rays, oneTBB for threads.
//
// Light units follow the engine (and ReferenceRenderer): a diffuse surface of albedo a facing the
// sun has radiance a * sun.color * sun.intensity, so the sun delivers irradiance
// pi * color * intensity; point and spot lights likewise deliver pi * color * intensity *
// attenuation (ReferenceScene.h) on a surface facing them. A sun of angular diameter theta is a
// disc of uniform radiance color * intensity / sin^2(theta / 2), the same irradiance at normal
// incidence. The sky (options.environment, else options.sky, else the constant scene.ambient) is
// radiance from every direction not blocked by geometry; a diffuse surface under it alone has
// radiance a * sky. Only the environment map is importance sampled (next-event estimation with
// MIS against BRDF sampling); the other two are found by BRDF sampling alone.
#include "penumbra/core/Image.h"
#include "penumbra/core/Result.h"
#include "reference/MetallicRoughness.h"
#include "reference/EmbreeScene.h"
#include "reference/EnvironmentMap.h"
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <memory>

namespace penumbra {

struct PathTracerOptions {
    uint32_t width = 256;
    uint32_t height = 256;
    uint32_t samplesPerPixel = 16;
    uint32_t maxDepth = 8;      // surface interactions per path; 1 = direct light only
    uint32_t rouletteDepth = 3; // Russian roulette from this many interactions on
    uint32_t threads = 0;       // oneTBB arena size; 0: all cores. The image does not depend on it
    uint32_t tileSize = 16;     // pixels per tile side; tiles are the unit of parallel work
    uint64_t seed = 0x5EEDull;
    bool jitter = true; // box-filtered pixel area; false: every sample through the pixel centre
    // Sky radiance by unit direction, called from every thread at once; empty: scene.ambient.
    std::function<glm::vec3(glm::vec3 direction)> sky;
    // Set: the sky as an importance-sampled environment light (replaces sky and scene.ambient).
    // It must not hold the sun's disc, which stays the scene's sun light.
    std::shared_ptr<const EnvironmentMap> environment;
    // Secondary ray origins move this far off the surface along the geometric normal, in units
    // of the scene's size.
    float rayOffsetScale = 1e-5f;
};

struct PathTracedImage {
    // Mean linear RGB over the samples; alpha: the fraction of samples whose camera ray hit a surface.
    ImageF mean;
    // Standard error of the mean per pixel (sample standard deviation / sqrt(spp)): RGB per
    // channel, alpha for luminance Y = 0.2126 R + 0.7152 G + 0.0722 B. 0 with one sample.
    ImageF standardError;
    uint64_t rays = 0;           // camera, bounce and shadow rays traced
    uint64_t invalidSamples = 0; // non-finite path results, counted as black
};

class PathTracer {
public:
    // Fails if Embree cannot build the scene. `buildThreads` caps Embree's build threads (0: all).
    static Result<std::unique_ptr<PathTracer>> create(const ReferenceScene& scene, uint32_t buildThreads = 0);

    PathTracedImage render(const PathTracerOptions& options) const;
    // The sun's share of the disc seen from the surface under each pixel centre (the GPU's shadow
    // factor, where the reference is the disc sun): `samples` rays over the disc (one for a point
    // sun), 0 where the shading normal faces away from the sun's centre; alpha 1 on hits. Uses
    // width, height, threads, seed and rayOffsetScale of `options`; bit-identical for any threads.
    ImageF sunVisibility(const PathTracerOptions& options, uint32_t samples) const;

    const EmbreeScene& scene() const { return *mScene; }

private:
    struct Context;

    PathTracer() = default;
    glm::vec3 tracePath(Context& context, uint32_t x, uint32_t y, bool& cameraHit) const;

    std::unique_ptr<EmbreeScene> mScene;
    glm::vec3 mToSun{0.0f, 1.0f, 0.0f};
    glm::vec3 mSunRadiance{0.0f};    // disc radiance, or irradiance / pi for a delta sun
    float mSunOneMinusCos = 0.0f;    // 1 - cos(half angle); 0 for a delta sun
    glm::vec3 mAmbient{0.0f};
    // By SurfaceKind, then object: the MetallicRoughness materials' lobes (empty for the others).
    std::array<std::vector<std::optional<MetallicRoughnessLobe>>, 3> mLobes;
    // Lobe tables over roughness, when a MetallicRoughness material has a metallic-roughness texture.
    std::unique_ptr<MetallicRoughnessTable> mRoughnessTable;
    std::vector<PointLight> mPointLights;
    std::vector<SpotLight> mSpotLights;
    glm::dmat4 mInvViewProj{1.0};
    float mOffsetScale = 1.0f; // size the ray offset is relative to
};

} // namespace penumbra
