// SPDX-License-Identifier: MIT
#include "support/ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace penumbra {
namespace {

bool wellFormed(const Image8& image) {
    return image.rgba.size() == size_t(image.width) * image.height * 4;
}

bool sameSize(const Image8& a, const Image8& b) {
    return a.width == b.width && a.height == b.height && wellFormed(a) && wellFormed(b);
}

int rgbDiff(const uint8_t* a, const uint8_t* b) {
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(int(a[c]) - int(b[c])));
    return diff;
}

void setPixel(Image8& image, uint32_t x, uint32_t y, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* p = image.pixel(x, y);
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
}

} // namespace

CompareResult compareImages(const Image8& actual, const Image8& expected, int tolerancePerChannel) {
    CompareResult result;
    if (!sameSize(actual, expected)) {
        result.sizeMismatch = true;
        return result;
    }
    uint64_t total = uint64_t(actual.width) * actual.height;
    for (size_t i = 0; i < actual.rgba.size(); i += 4) {
        int diff = rgbDiff(&actual.rgba[i], &expected.rgba[i]);
        result.maxChannelDiff = std::max(result.maxChannelDiff, diff);
        if (diff > tolerancePerChannel) result.pixelsOver++;
    }
    result.fractionWithin = total == 0 ? 1.0 : double(total - result.pixelsOver) / double(total);
    return result;
}

Image8 makeDiffImage(const Image8& actual, const Image8& expected, int tolerancePerChannel) {
    bool actualOk = wellFormed(actual);
    bool expectedOk = wellFormed(expected);
    Image8 diff;
    diff.width = std::max(actualOk ? actual.width : 0u, expectedOk ? expected.width : 0u);
    diff.height = std::max(actualOk ? actual.height : 0u, expectedOk ? expected.height : 0u);
    diff.rgba.assign(size_t(diff.width) * diff.height * 4, 0);
    auto inside = [](const Image8& image, bool ok, uint32_t x, uint32_t y) {
        return ok && x < image.width && y < image.height;
    };
    for (uint32_t y = 0; y < diff.height; ++y) {
        for (uint32_t x = 0; x < diff.width; ++x) {
            bool inActual = inside(actual, actualOk, x, y);
            bool inExpected = inside(expected, expectedOk, x, y);
            if (!inActual || !inExpected) {
                setPixel(diff, x, y, 255, 0, 0);
                continue;
            }
            const uint8_t* e = expected.pixel(x, y);
            int d = rgbDiff(actual.pixel(x, y), e);
            if (d > tolerancePerChannel) {
                setPixel(diff, x, y, uint8_t(std::min(255, 128 + d)), 0, 0);
            } else {
                auto grey = uint8_t(std::lround((0.299 * e[0] + 0.587 * e[1] + 0.114 * e[2]) * 0.5));
                setPixel(diff, x, y, grey, grey, grey);
            }
        }
    }
    return diff;
}

double rmse(const ImageF& a, const ImageF& b) {
    size_t pixels = size_t(a.width) * a.height;
    if (a.width != b.width || a.height != b.height || a.rgba.size() != pixels * 4 || b.rgba.size() != pixels * 4) {
        return std::numeric_limits<double>::infinity();
    }
    if (pixels == 0) return 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) {
            double d = double(a.rgba[i + c]) - double(b.rgba[i + c]);
            sum += d * d;
        }
    }
    return std::sqrt(sum / double(pixels * 3));
}

} // namespace penumbra
