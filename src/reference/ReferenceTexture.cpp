// SPDX-License-Identifier: MIT
#include "reference/ReferenceTexture.h"

#include <cmath>

namespace penumbra {
namespace {

// The sRGB transfer function's inverse (IEC 61966-2-1), in double precision.
float srgbToLinear(double c) {
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

} // namespace

ReferenceTexture::ReferenceTexture(std::shared_ptr<const Image8> image, bool srgb)
    : mImage(std::move(image)), mSrgb(srgb) {
    for (int i = 0; i < 256; ++i) mDecode[size_t(i)] = srgb ? srgbToLinear(i / 255.0) : float(i) / 255.0f;
    uint64_t h = 0xCBF29CE484222325ull;
    auto add = [&h](uint8_t b) { h = (h ^ b) * 0x100000001B3ull; };
    for (uint32_t v : {mImage->width, mImage->height, uint32_t(srgb)})
        for (int k = 0; k < 4; ++k) add(uint8_t(v >> (8 * k)));
    for (uint8_t b : mImage->rgba) add(b);
    mHash = h;
}

ReferenceTexture::Footprint ReferenceTexture::footprint(glm::vec2 uv) const {
    const uint32_t w = mImage->width, h = mImage->height;
    // Texel centres at (i + 0.5) / size; repeat keeps the fractional part of the lower index.
    const double x = double(uv.x) * w - 0.5, y = double(uv.y) * h - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    auto wrap = [](double i, uint32_t n) {
        const double m = std::fmod(i, double(n));
        return uint32_t(m < 0.0 ? m + n : m) % n;
    };
    const uint32_t x0 = wrap(fx, w), y0 = wrap(fy, h);
    return {x0, (x0 + 1) % w, y0, (y0 + 1) % h, float(x - fx), float(y - fy)};
}

glm::vec4 ReferenceTexture::texel(uint32_t x, uint32_t y) const {
    const uint8_t* p = mImage->pixel(x, y);
    return {mDecode[p[0]], mDecode[p[1]], mDecode[p[2]], float(p[3]) / 255.0f};
}

glm::vec4 ReferenceTexture::sample(glm::vec2 uv) const {
    const Footprint f = footprint(uv);
    const glm::vec4 top = glm::mix(texel(f.x0, f.y0), texel(f.x1, f.y0), f.fx);
    const glm::vec4 bottom = glm::mix(texel(f.x0, f.y1), texel(f.x1, f.y1), f.fx);
    return glm::mix(top, bottom, f.fy);
}

float ReferenceTexture::sampleAlpha(glm::vec2 uv) const {
    const Footprint f = footprint(uv);
    auto a = [&](uint32_t x, uint32_t y) { return float(mImage->pixel(x, y)[3]) / 255.0f; };
    // The same arithmetic as sample()'s glm::mix, so both agree to the bit on alpha.
    const float top = a(f.x0, f.y0) * (1.0f - f.fx) + a(f.x1, f.y0) * f.fx;
    const float bottom = a(f.x0, f.y1) * (1.0f - f.fx) + a(f.x1, f.y1) * f.fx;
    return top * (1.0f - f.fy) + bottom * f.fy;
}

} // namespace penumbra
