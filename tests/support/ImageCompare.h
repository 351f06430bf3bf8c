// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"

#include <cstdint>

namespace penumbra {

struct CompareResult {
    double fractionWithin = 0;  // pixels whose RGB channels all lie within tolerance, 0..1
    int maxChannelDiff = 0;     // largest absolute RGB difference over the image
    uint64_t pixelsOver = 0;    // pixels with any RGB channel over tolerance
    bool sizeMismatch = false;  // dimensions differ (or a buffer does not match its dimensions)
};

// Compares RGB only; alpha is ignored. On size mismatch only sizeMismatch is set.
CompareResult compareImages(const Image8& actual, const Image8& expected, int tolerancePerChannel);

// Grey (luminance) copy of `expected`, halved in brightness, with every pixel over tolerance
// drawn red, brighter for larger differences. On size mismatch the image covers both sizes and
// pixels present in only one of them are pure red.
Image8 makeDiffImage(const Image8& actual, const Image8& expected, int tolerancePerChannel);

// Root mean square difference over the RGB channels; infinity when sizes differ.
double rmse(const ImageF& a, const ImageF& b);

} // namespace penumbra
