// SPDX-License-Identifier: MIT
#include "bench/SkyEnvironment.h"

#include "reference/ReferenceCache.h"
#include "render/AtmosphereModel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace penumbra {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr double kMinAltitudeMetres = 1.0; // the engine holds the camera this far above the ground

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

} // namespace

SkyEnvironmentOptions quickSkyEnvironmentOptions() {
    SkyEnvironmentOptions o;
    o.physical.width = 128;
    o.physical.height = 64;
    o.physical.multipleWidth = 32;
    o.physical.multipleHeight = 16;
    o.physical.samples = 128;
    o.gradientWidth = 128;
    o.gradientHeight = 64;
    return o;
}

std::string defaultReferenceCacheFolder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/penumbra/reference";
    if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/penumbra/reference";
    return (std::filesystem::temp_directory_path() / "penumbra-reference").string();
}

glm::vec3 gradientSkyRadiance(glm::vec3 d, const SceneView& view, const SkySettings& sky) {
    d = glm::normalize(d);
    const glm::vec3 sun = glm::normalize(view.sunDirection);
    // The base gradient: zenith blue to a pale horizon (sqrt of the elevation's sine), a darker
    // ground four times faster below it.
    const glm::vec3 zenith(0.08f, 0.25f, 0.75f), horizon(0.5f, 0.65f, 0.9f), ground(0.25f, 0.23f, 0.2f);
    glm::vec3 radiance = d.y >= 0.0f ? glm::mix(horizon, zenith, std::sqrt(d.y))
                                     : glm::mix(horizon, ground, std::min(1.0f, -d.y * 4.0f));
    // Darkened as the sun sinks (x0.1 at sun.y <= -0.1, x1 from 0.45).
    radiance *= glm::mix(0.1f, 1.0f, smoothstep(-0.1f, 0.45f, sun.y));
    if (!(view.sunIntensity > 0.0f)) return radiance;
    const glm::vec3 sunRadiance = view.sunColor * view.sunIntensity;
    // A band of the sun's colour along the horizon on its side, gone once the sun is above ~17 deg.
    const float dusk = 1.0f - smoothstep(0.0f, 0.3f, sun.y);
    if (dusk > 0.0f) {
        const glm::vec2 sunXz = glm::normalize(glm::vec2(sun.x, sun.z) + glm::vec2(1e-5f));
        const float towardSun = 0.5f + 0.5f * glm::dot(glm::normalize(glm::vec2(d.x, d.z) + glm::vec2(1e-5f)), sunXz);
        const float h = 1.0f - std::abs(d.y), h2 = h * h;
        radiance += dusk * sunRadiance * (0.5f * h2 * h2 * h2) * (towardSun * towardSun);
    }
    // The glow around the sun: strength * cos^exponent, times 0.05.
    const float c = glm::dot(d, sun);
    if (c > 0.0f) radiance += sunRadiance * (0.05f * sky.glowStrength * std::pow(c, sky.glowExponent));
    return radiance;
}

Result<std::shared_ptr<const EnvironmentMap>> skyEnvironment(const SceneView& view, const RenderSettings& settings,
                                                             const SkyEnvironmentOptions& options, bool* fromCache) {
    if (fromCache) *fromCache = false;
    if (settings.sky.model != int(SkyModel::Physical)) {
        const uint32_t w = std::max(options.gradientWidth, 1u), h = std::max(options.gradientHeight, 1u);
        std::vector<glm::vec3> texels(size_t(w) * h);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                texels[size_t(y) * w + x] = gradientSkyRadiance(EnvironmentMap::texelDirection(x, y, w, h), view, settings.sky);
        return std::make_shared<const EnvironmentMap>(w, h, std::move(texels));
    }
    const AtmosphereParams params = atmosphereParams(settings.atmosphere);
    const double altitude = std::max(double(view.cameraPosition.y) * settings.atmosphere.metresPerUnit, kMinAltitudeMetres);
    const ReferenceCache cache(options.cacheFolder.empty() ? defaultReferenceCacheFolder() : options.cacheFolder);
    auto table = cachedAtmosphereTable(&cache, params, altitude, glm::dvec3(glm::normalize(view.sunDirection)),
                                       options.physical, fromCache);
    if (!table) return Error{"the physical sky's table: " + table.error().message};
    // Per unit sun illuminance; the engine's sun delivers pi * colour * intensity (before the
    // horizon fade, as the sky's LUTs are lit).
    const glm::vec3 scale = kPi * view.sunColor * view.sunLightIntensity;
    for (glm::vec3& t : *table) t *= scale;
    return std::make_shared<const EnvironmentMap>(options.physical.width, options.physical.height, std::move(*table));
}

} // namespace penumbra
