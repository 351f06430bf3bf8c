// SPDX-License-Identifier: MIT
#pragma once
// Image error metrics for comparing GPU output with the reference.
//
// Masks: empty selects every pixel; otherwise one entry per pixel (row-major, row 0 at the top),
// nonzero = included. Colour metrics use RGB and ignore alpha. Every metric returns NaN when the
// inputs cannot be compared: sizes differ, a buffer does not match its dimensions, the mask has
// the wrong size, or it selects no pixel.
#include "penumbra/core/Image.h"

#include <cstdint>
#include <vector>

// A namespace of its own: tests/support/ImageCompare.h already declares penumbra::rmse(ImageF,
// ImageF), and a default mask argument here would make two-argument calls ambiguous.
namespace penumbra::metrics {

using PixelMask = std::vector<uint8_t>;

// Root mean square difference over the selected pixels' RGB channels.
double rmse(const ImageF& a, const ImageF& b, const PixelMask& mask = {});
// 10 log10(peak^2 / MSE) in dB; +infinity for identical images.
double psnr(const ImageF& a, const ImageF& b, double peak, const PixelMask& mask = {});
// Largest |a - b| over the selected RGB channels.
double maxAbsError(const ImageF& a, const ImageF& b, const PixelMask& mask = {});

// As above on 8-bit displayed values, in units of one code value (0..255); PSNR peak 255.
double rmse(const Image8& a, const Image8& b, const PixelMask& mask = {});
double psnr(const Image8& a, const Image8& b, const PixelMask& mask = {});
double maxAbsError(const Image8& a, const Image8& b, const PixelMask& mask = {});

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) on luminance Y = 0.2126 R + 0.7152 G + 0.0722 B
// of the stored values: 11x11 Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, averaged over
// the windows lying wholly inside the image whose centre pixel is selected (no downsampling).
// NaN for images under 11 pixels on a side.
double ssim(const ImageF& a, const ImageF& b, double dynamicRange, const PixelMask& mask = {});
double ssim(const Image8& a, const Image8& b, const PixelMask& mask = {}); // dynamic range 255

// Fraction of the selected pixels whose lit state (zero / nonzero) differs between the two.
double shadowMisclassification(const std::vector<uint8_t>& referenceLit, const std::vector<uint8_t>& testLit,
                               const PixelMask& mask = {});

// The largest RGB value of the selected pixels (a PSNR peak, an SSIM dynamic range); 0 if none.
double brightestChannel(const ImageF& image, const PixelMask& mask = {});

// Per pixel 1 where the red channel of a shadow-factor image (the GPU's DebugView::ShadowFactor)
// is at least `threshold`, else 0: the lit mask shadowMisclassification compares.
std::vector<uint8_t> litMask(const ImageF& shadowFactor, float threshold = 0.5f);

} // namespace penumbra::metrics
