// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

// 8-bit RGBA, 4 bytes per pixel, row-major with row 0 at the top.
struct Image8 {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;

    // Precondition: x < width, y < height, rgba.size() == width * height * 4.
    uint8_t* pixel(uint32_t x, uint32_t y) { return rgba.data() + offset(x, y); }
    const uint8_t* pixel(uint32_t x, uint32_t y) const { return rgba.data() + offset(x, y); }

private:
    size_t offset(uint32_t x, uint32_t y) const { return (size_t(y) * width + x) * 4; }
};

// Linear float RGBA, 4 floats per pixel, row-major with row 0 at the top.
struct ImageF {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;

    // Precondition: x < width, y < height, rgba.size() == width * height * 4.
    glm::vec4 at(uint32_t x, uint32_t y) const {
        const float* p = rgba.data() + offset(x, y);
        return {p[0], p[1], p[2], p[3]};
    }
    void set(uint32_t x, uint32_t y, glm::vec4 value) {
        float* p = rgba.data() + offset(x, y);
        p[0] = value.r;
        p[1] = value.g;
        p[2] = value.b;
        p[3] = value.a;
    }

private:
    size_t offset(uint32_t x, uint32_t y) const { return (size_t(y) * width + x) * 4; }
};

// Limits applied before any pixel data is decoded.
inline constexpr uint32_t kMaxImageSide = 16384;
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;
inline constexpr uint64_t kMaxImageFileBytes = uint64_t(256) << 20;

// Creates missing parent folders, writes a temporary file in the target folder and renames it
// over `path`, so readers never see a partial PNG.
Status writePng(const std::string& path, const Image8& image);

// Decodes PNG, JPEG or BMP (checked by magic number) into 4-channel RGBA.
Result<Image8> readImage8(const std::string& path);

// As readImage8, from memory; `nameForErrors` identifies the source in error messages.
Result<Image8> decodeImage8(const uint8_t* data, size_t size, const std::string& nameForErrors);

} // namespace penumbra
