// SPDX-License-Identifier: MIT
#include "reference/ErrorHeatMap.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {
float luminance(const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
} // namespace

Image8 errorHeatMap(const ImageF& image, const ImageF& reference, const metrics::PixelMask& mask) {
    Image8 out{image.width, image.height, std::vector<uint8_t>(size_t(image.width) * image.height * 4, 255)};
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const size_t i = size_t(y) * image.width + x;
            uint8_t* p = &out.rgba[i * 4];
            if (!mask.empty() && !mask[i]) {
                p[0] = p[1] = p[2] = 96;
                continue;
            }
            const float r = luminance(reference.at(x, y));
            const float e = std::abs(luminance(image.at(x, y)) - r) / std::max(r, 1e-3f);
            const float t = std::clamp(e / 0.5f, 0.0f, 1.0f);
            p[0] = uint8_t(255.0f * std::clamp(3.0f * t - 1.0f, 0.0f, 1.0f));
            p[1] = uint8_t(255.0f * std::clamp(3.0f * t - 2.0f, 0.0f, 1.0f));
            p[2] = uint8_t(255.0f * std::clamp(t < 1.0f / 3.0f ? 3.0f * t : 2.0f - 3.0f * t, 0.0f, 1.0f));
        }
    return out;
}

} // namespace penumbra
