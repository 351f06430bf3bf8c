// SPDX-License-Identifier: MIT
#pragma once
// A material texture as the engine's material sampler reads it (ResourceManager's one sampler:
// linear filter, repeat, no mipmaps): bilinear between the four nearest texel centres, texel
// (0, 0) at uv (0, 0) = the image's top-left. An sRGB texture's colour channels are decoded to
// linear per texel before filtering, as a Vulkan sRGB format is; alpha is always linear.
// No mip level is chosen: where the engine's view minifies a texture both read the finest level.
#include "penumbra/core/Image.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>

namespace penumbra {

class ReferenceTexture {
public:
    // `image` is shared, not copied (the decoded data the engine uploaded); it must be non-empty
    // and hold width * height * 4 bytes.
    ReferenceTexture(std::shared_ptr<const Image8> image, bool srgb);

    // Filtered RGBA at uv (any real uv: repeat wraps it).
    glm::vec4 sample(glm::vec2 uv) const;
    // Alpha alone (the alpha test's cheaper read).
    float sampleAlpha(glm::vec2 uv) const;

    bool srgb() const { return mSrgb; }
    const Image8& image() const { return *mImage; }
    // FNV-1a over size, colour space and texels (the reference cache's key).
    uint64_t contentHash() const { return mHash; }

private:
    struct Footprint {
        uint32_t x0, x1, y0, y1;
        float fx, fy;
    };
    Footprint footprint(glm::vec2 uv) const;
    glm::vec4 texel(uint32_t x, uint32_t y) const;

    std::shared_ptr<const Image8> mImage;
    bool mSrgb = true;
    std::array<float, 256> mDecode{}; // 8-bit colour value -> linear
    uint64_t mHash = 0;
};

} // namespace penumbra
