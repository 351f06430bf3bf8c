// SPDX-License-Identifier: MIT
#pragma once
// The sky the engine shows, as the path tracer's environment light (EnvironmentMap): the physical
// sky from the CPU atmosphere reference (not the shaders' LUTs), or the seed's painted gradient
// from its documented formula (common.glsl's skyRadiance). Neither holds the sun's disc: the
// reference scene's sun is that light (SceneReference), so nothing is counted twice.
#include "penumbra/core/Result.h"
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "reference/AtmosphereEnvironment.h"
#include "reference/EnvironmentMap.h"

#include <memory>
#include <string>

namespace penumbra {

struct SkyEnvironmentOptions {
    AtmosphereTableOptions physical; // the physical sky's table (sizes and samples measured in docs/path-tracer.md)
    uint32_t gradientWidth = 256, gradientHeight = 128;
    std::string cacheFolder; // physical tables kept here; empty: defaultReferenceCacheFolder()
};

// --quick's table: 128 x 64 single scattering, 32 x 16 x 128 paths for the higher orders (about
// 4 % mean error on the sky, 1 % on irradiance; docs/path-tracer.md).
SkyEnvironmentOptions quickSkyEnvironmentOptions();

// $XDG_CACHE_HOME/penumbra/reference, else ~/.cache/penumbra/reference.
std::string defaultReferenceCacheFolder();

// The painted sky toward unit d for this view (the gradient darkened as the sun sinks, the dusk
// band and the glow around the sun, all fading with the sun), without the sun's disc.
glm::vec3 gradientSkyRadiance(glm::vec3 d, const SceneView& view, const SkySettings& sky);

// settings.sky.model's sky for `view` in the engine's radiance units. *fromCache (physical only)
// says whether its table was loaded from the cache.
Result<std::shared_ptr<const EnvironmentMap>> skyEnvironment(const SceneView& view, const RenderSettings& settings,
                                                             const SkyEnvironmentOptions& options = {},
                                                             bool* fromCache = nullptr);

} // namespace penumbra
