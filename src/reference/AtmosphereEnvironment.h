// SPDX-License-Identifier: MIT
#pragma once
// The physical sky as the path tracer's environment: a latitude-longitude table (EnvironmentMap's
// layout) of AtmosphereReference's sky luminance per unit sun illuminance, seen from `altitude`
// metres above the ground, world +Y up (the engine's flat world: the planet is under the camera).
// Single scattering (deterministic Simpson) at the table's resolution, plus every higher order
// (Monte Carlo) at a coarser one, interpolated bilinearly: multiple scattering is smooth, and
// the costly part. The sun itself (a delta) is never in the table.
#include "penumbra/core/Result.h"
#include "penumbra/render/AtmosphereParams.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra {

class ReferenceCache;

struct AtmosphereTableOptions {
    uint32_t width = 256, height = 128;         // single scattering
    uint32_t multipleWidth = 64, multipleHeight = 32; // orders >= 2
    uint32_t stepsPerSegment = 16;              // Simpson steps (AtmosphereOptions)
    uint32_t samples = 1024;                    // Monte Carlo paths per multiple-scattering texel
    uint64_t seed = 0x5EEDull;
    uint32_t threads = 0; // 0: all cores. The table does not depend on it
};

// Everything that decides the table's values (not threads).
uint64_t atmosphereTableKey(const AtmosphereParams& params, double altitude, glm::dvec3 toSun,
                            const AtmosphereTableOptions& options);

// width * height values, row 0 at the zenith. Fails where params.valid() does.
Result<std::vector<glm::vec3>> atmosphereTable(const AtmosphereParams& params, double altitude, glm::dvec3 toSun,
                                               const AtmosphereTableOptions& options);

// As atmosphereTable, kept in `cache` (may be null: no cache) under atmosphereTableKey; a store
// failure is an error. *fromCache says whether it was loaded.
Result<std::vector<glm::vec3>> cachedAtmosphereTable(const ReferenceCache* cache, const AtmosphereParams& params,
                                                     double altitude, glm::dvec3 toSun,
                                                     const AtmosphereTableOptions& options, bool* fromCache = nullptr);

} // namespace penumbra
