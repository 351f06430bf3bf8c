// SPDX-License-Identifier: MIT
#pragma once
// The GPU's physical sky against the CPU atmosphere reference (src/reference/AtmosphereReference,
// written independently of the LUT shaders), at a grid of the view's pixels.
#include "penumbra/core/Image.h"
#include "penumbra/render/SceneView.h"
#include "reference/AtmosphereReference.h"

#include <glm/glm.hpp>

#include <vector>

namespace penumbra {

struct SkySample {
    uint32_t x = 0, y = 0;    // pixel
    glm::dvec3 direction{0.0}; // world, unit
};

// Every `step`-th pixel of a width x height view (pixel centres, Vulkan's clip conventions).
std::vector<SkySample> skySamples(const SceneView& view, uint32_t width, uint32_t height, uint32_t step);

// The reference's luminance per unit sun illuminance toward each sample from a camera at
// `altitude` metres (all orders: deterministic single scattering plus Monte Carlo for orders >= 2).
std::vector<glm::dvec3> referenceSky(const AtmosphereReference& reference, double altitude, glm::dvec3 toSun,
                                     const std::vector<SkySample>& samples);

struct SkyError {
    double psnrDb = 0.0;      // over the samples, peak = the brightest reference channel
    double meanRelative = 0.0; // mean over samples of |gpu - ref| / ref in luminance
    double maxRelative = 0.0;
    double colourDeg = 0.0;   // mean angle between the RGB vectors (hue and saturation, not brightness)
    size_t count = 0;         // samples compared (reference luminance above a floor)
};

// `scale` turns the reference's per-illuminance values into the HDR image's units.
SkyError compareSky(const ImageF& hdr, const std::vector<SkySample>& samples, const std::vector<glm::dvec3>& reference,
                    double scale);

} // namespace penumbra
