// SPDX-License-Identifier: MIT
#include "reference/ImageMetrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace penumbra::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kSsimRadius = 5; // 11x11 window
constexpr double kSsimSigma = 1.5;
constexpr double kSsimK1 = 0.01;
constexpr double kSsimK2 = 0.03;

template <class Image>
bool consistent(const Image& image, size_t channelsPerPixel) {
    return image.rgba.size() == size_t(image.width) * image.height * channelsPerPixel;
}

template <class Image>
bool comparable(const Image& a, const Image& b, const PixelMask& mask) {
    if (a.width != b.width || a.height != b.height || !consistent(a, 4) || !consistent(b, 4)) return false;
    return mask.empty() || mask.size() == size_t(a.width) * a.height;
}

bool selected(const PixelMask& mask, size_t pixel) { return mask.empty() || mask[pixel] != 0; }

struct ErrorStats {
    double sumSquared = 0.0;
    double maxAbs = 0.0;
    size_t pixels = 0;
};

template <class Image>
ErrorStats errorStats(const Image& a, const Image& b, const PixelMask& mask) {
    ErrorStats s;
    const size_t count = size_t(a.width) * a.height;
    for (size_t i = 0; i < count; ++i) {
        if (!selected(mask, i)) continue;
        ++s.pixels;
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(a.rgba[i * 4 + c]) - double(b.rgba[i * 4 + c]);
            s.sumSquared += d * d;
            s.maxAbs = std::max(s.maxAbs, std::abs(d));
        }
    }
    return s;
}

template <class Image>
double rmseOf(const Image& a, const Image& b, const PixelMask& mask) {
    if (!comparable(a, b, mask)) return kNaN;
    const ErrorStats s = errorStats(a, b, mask);
    return s.pixels ? std::sqrt(s.sumSquared / double(s.pixels * 3)) : kNaN;
}

template <class Image>
double psnrOf(const Image& a, const Image& b, double peak, const PixelMask& mask) {
    if (!comparable(a, b, mask)) return kNaN;
    const ErrorStats s = errorStats(a, b, mask);
    if (!s.pixels) return kNaN;
    const double mse = s.sumSquared / double(s.pixels * 3);
    if (mse == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / mse);
}

template <class Image>
double maxAbsOf(const Image& a, const Image& b, const PixelMask& mask) {
    if (!comparable(a, b, mask)) return kNaN;
    const ErrorStats s = errorStats(a, b, mask);
    return s.pixels ? s.maxAbs : kNaN;
}

template <class Image>
std::vector<double> luminance(const Image& image) {
    std::vector<double> y(size_t(image.width) * image.height);
    for (size_t i = 0; i < y.size(); ++i)
        y[i] = 0.2126 * double(image.rgba[i * 4]) + 0.7152 * double(image.rgba[i * 4 + 1]) +
               0.0722 * double(image.rgba[i * 4 + 2]);
    return y;
}

// Normalised 1D Gaussian; the 2D window is its outer product.
std::array<double, 2 * kSsimRadius + 1> gaussianWeights() {
    std::array<double, 2 * kSsimRadius + 1> w{};
    double sum = 0.0;
    for (int i = -kSsimRadius; i <= kSsimRadius; ++i) {
        w[size_t(i + kSsimRadius)] = std::exp(-double(i * i) / (2.0 * kSsimSigma * kSsimSigma));
        sum += w[size_t(i + kSsimRadius)];
    }
    for (double& v : w) v /= sum;
    return w;
}

// 'Valid' separable filtering: output (w - 10) x (h - 10), entry (x, y) centred on input
// (x + 5, y + 5).
std::vector<double> filterValid(const std::vector<double>& in, uint32_t w, uint32_t h) {
    const auto g = gaussianWeights();
    const uint32_t ow = w - 2 * kSsimRadius, oh = h - 2 * kSsimRadius;
    std::vector<double> rows(size_t(ow) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < ow; ++x) {
            double sum = 0.0;
            for (size_t k = 0; k < g.size(); ++k) sum += g[k] * in[size_t(y) * w + x + k];
            rows[size_t(y) * ow + x] = sum;
        }
    std::vector<double> out(size_t(ow) * oh);
    for (uint32_t y = 0; y < oh; ++y)
        for (uint32_t x = 0; x < ow; ++x) {
            double sum = 0.0;
            for (size_t k = 0; k < g.size(); ++k) sum += g[k] * rows[(size_t(y) + k) * ow + x];
            out[size_t(y) * ow + x] = sum;
        }
    return out;
}

template <class Image>
double ssimOf(const Image& a, const Image& b, double dynamicRange, const PixelMask& mask) {
    if (!comparable(a, b, mask)) return kNaN;
    const uint32_t w = a.width, h = a.height;
    if (w < 2 * kSsimRadius + 1 || h < 2 * kSsimRadius + 1) return kNaN;
    const std::vector<double> x = luminance(a), y = luminance(b);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const std::vector<double> muX = filterValid(x, w, h), muY = filterValid(y, w, h);
    const std::vector<double> eXX = filterValid(xx, w, h), eYY = filterValid(yy, w, h), eXY = filterValid(xy, w, h);
    const double c1 = (kSsimK1 * dynamicRange) * (kSsimK1 * dynamicRange);
    const double c2 = (kSsimK2 * dynamicRange) * (kSsimK2 * dynamicRange);
    const uint32_t ow = w - 2 * kSsimRadius, oh = h - 2 * kSsimRadius;
    double sum = 0.0;
    size_t windows = 0;
    for (uint32_t oy = 0; oy < oh; ++oy)
        for (uint32_t ox = 0; ox < ow; ++ox) {
            if (!selected(mask, size_t(oy + kSsimRadius) * w + ox + kSsimRadius)) continue;
            const size_t i = size_t(oy) * ow + ox;
            const double mx = muX[i], my = muY[i];
            const double vx = eXX[i] - mx * mx, vy = eYY[i] - my * my, cxy = eXY[i] - mx * my;
            sum += ((2.0 * mx * my + c1) * (2.0 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++windows;
        }
    return windows ? sum / double(windows) : kNaN;
}

} // namespace

double rmse(const ImageF& a, const ImageF& b, const PixelMask& mask) { return rmseOf(a, b, mask); }
double psnr(const ImageF& a, const ImageF& b, double peak, const PixelMask& mask) { return psnrOf(a, b, peak, mask); }
double maxAbsError(const ImageF& a, const ImageF& b, const PixelMask& mask) { return maxAbsOf(a, b, mask); }

double rmse(const Image8& a, const Image8& b, const PixelMask& mask) { return rmseOf(a, b, mask); }
double psnr(const Image8& a, const Image8& b, const PixelMask& mask) { return psnrOf(a, b, 255.0, mask); }
double maxAbsError(const Image8& a, const Image8& b, const PixelMask& mask) { return maxAbsOf(a, b, mask); }

double ssim(const ImageF& a, const ImageF& b, double dynamicRange, const PixelMask& mask) {
    return ssimOf(a, b, dynamicRange, mask);
}
double ssim(const Image8& a, const Image8& b, const PixelMask& mask) { return ssimOf(a, b, 255.0, mask); }

double brightestChannel(const ImageF& image, const PixelMask& mask) {
    double peak = 0.0;
    for (size_t i = 0; i * 4 < image.rgba.size(); ++i)
        if (selected(mask, i))
            for (size_t k = 0; k < 3; ++k) peak = std::max(peak, double(image.rgba[i * 4 + k]));
    return peak;
}

std::vector<uint8_t> litMask(const ImageF& shadowFactor, float threshold) {
    std::vector<uint8_t> lit(size_t(shadowFactor.width) * shadowFactor.height);
    for (size_t i = 0; i < lit.size() && i * 4 < shadowFactor.rgba.size(); ++i)
        lit[i] = shadowFactor.rgba[i * 4] >= threshold ? 1 : 0;
    return lit;
}

double shadowMisclassification(const std::vector<uint8_t>& referenceLit, const std::vector<uint8_t>& testLit,
                               const PixelMask& mask) {
    if (referenceLit.size() != testLit.size() || (!mask.empty() && mask.size() != referenceLit.size()))
        return kNaN;
    size_t pixels = 0, differing = 0;
    for (size_t i = 0; i < referenceLit.size(); ++i) {
        if (!selected(mask, i)) continue;
        ++pixels;
        if ((referenceLit[i] != 0) != (testLit[i] != 0)) ++differing;
    }
    return pixels ? double(differing) / double(pixels) : kNaN;
}

} // namespace penumbra::metrics
