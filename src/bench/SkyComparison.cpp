// SPDX-License-Identifier: MIT
#include "bench/SkyComparison.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

double luminance(glm::dvec3 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

} // namespace

std::vector<SkySample> skySamples(const SceneView& view, uint32_t width, uint32_t height, uint32_t step) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(view.proj) * glm::dmat4(view.view));
    std::vector<SkySample> out;
    step = std::max(step, 1u);
    for (uint32_t y = step / 2; y < height; y += step)
        for (uint32_t x = step / 2; x < width; x += step) {
            const glm::dvec2 ndc{(x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0};
            const glm::dvec4 a = inv * glm::dvec4(ndc, 0.0, 1.0), b = inv * glm::dvec4(ndc, 1.0, 1.0);
            out.push_back({x, y, glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w)});
        }
    return out;
}

std::vector<glm::dvec3> referenceSky(const AtmosphereReference& reference, double altitude, glm::dvec3 toSun,
                                     const std::vector<SkySample>& samples) {
    const glm::dvec3 camera = positionAtAltitude(reference.params(), altitude);
    std::vector<glm::dvec3> out;
    out.reserve(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        const glm::dvec3 d = samples[i].direction;
        out.push_back(reference.singleScattering(camera, d, toSun) + reference.skyLuminance(camera, d, toSun, i));
    }
    return out;
}

SkyError compareSky(const ImageF& hdr, const std::vector<SkySample>& samples, const std::vector<glm::dvec3>& reference,
                    double scale) {
    SkyError e;
    double peak = 0.0;
    for (const glm::dvec3& r : reference) peak = std::max({peak, r.r * scale, r.g * scale, r.b * scale});
    const double floor = 1e-4 * peak;
    double squared = 0.0, relative = 0.0, colour = 0.0;
    for (size_t i = 0; i < samples.size() && i < reference.size(); ++i) {
        const glm::dvec3 want = reference[i] * scale;
        if (luminance(want) <= floor) continue;
        const glm::dvec3 got = glm::dvec3(glm::vec3(hdr.at(samples[i].x, samples[i].y)));
        const glm::dvec3 d = got - want;
        squared += glm::dot(d, d) / 3.0;
        const double rel = std::abs(luminance(got) - luminance(want)) / luminance(want);
        relative += rel;
        e.maxRelative = std::max(e.maxRelative, rel);
        const double lg = glm::length(got), lw = glm::length(want);
        if (lg > 0.0 && lw > 0.0)
            colour += glm::degrees(std::acos(std::clamp(glm::dot(got, want) / (lg * lw), -1.0, 1.0)));
        e.count++;
    }
    if (e.count == 0) return e;
    const double mse = squared / double(e.count);
    e.psnrDb = mse > 0.0 ? 10.0 * std::log10(peak * peak / mse) : 200.0;
    e.meanRelative = relative / double(e.count);
    e.colourDeg = colour / double(e.count);
    return e;
}

} // namespace penumbra
