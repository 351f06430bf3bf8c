// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "reference/ImageMetrics.h"

namespace penumbra {

// |image - reference| in luminance over the reference's, as sRGB colours: 0 black, through blue,
// red and yellow, to white at 50 % and above; grey where `mask` leaves a pixel out (empty: none).
Image8 errorHeatMap(const ImageF& image, const ImageF& reference, const metrics::PixelMask& mask);

} // namespace penumbra
