// SPDX-License-Identifier: MIT
#include "reference/ImageMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace penumbra {
namespace {

ImageF patternF(uint32_t w, uint32_t h, uint32_t shift = 0) {
    ImageF image{w, h, std::vector<float>(size_t(w) * h * 4)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const float u = float(x + shift);
            const float v = 0.5f + 0.25f * std::sin(u * 0.7f) * std::cos(float(y) * 0.45f) + 0.15f * std::sin(u * 0.13f + float(y) * 0.3f);
            image.set(x, y, {v, 0.8f * v, 1.0f - v, 1.0f});
        }
    return image;
}

Image8 pattern8(uint32_t w, uint32_t h) {
    const ImageF f = patternF(w, h);
    Image8 image{w, h, std::vector<uint8_t>(f.rgba.size())};
    for (size_t i = 0; i < f.rgba.size(); ++i) image.rgba[i] = uint8_t(std::lround(std::clamp(f.rgba[i], 0.0f, 1.0f) * 200.0f) + 20);
    return image;
}

TEST(ImageMetricsTest, IdenticalImages) {
    const ImageF a = patternF(40, 30);
    EXPECT_EQ(metrics::rmse(a, a), 0.0);
    EXPECT_EQ(metrics::maxAbsError(a, a), 0.0);
    EXPECT_TRUE(std::isinf(metrics::psnr(a, a, 1.0)));
    EXPECT_GT(metrics::psnr(a, a, 1.0), 0.0);
    EXPECT_NEAR(metrics::ssim(a, a, 1.0), 1.0, 1e-12);
    const Image8 b = pattern8(40, 30);
    EXPECT_EQ(metrics::rmse(b, b), 0.0);
    EXPECT_TRUE(std::isinf(metrics::psnr(b, b)));
    EXPECT_NEAR(metrics::ssim(b, b), 1.0, 1e-12);
}

TEST(ImageMetricsTest, KnownErrorsGiveKnownValues) {
    const ImageF a = patternF(32, 24);
    ImageF b = a;
    // Every RGB channel off by exactly +-0.05, alpha by a lot (ignored).
    for (size_t i = 0; i < b.rgba.size(); ++i) b.rgba[i] += (i % 4 == 3) ? 7.0f : ((i / 4) % 2 ? 0.05f : -0.05f);
    EXPECT_NEAR(metrics::rmse(a, b), 0.05, 1e-6);
    EXPECT_NEAR(metrics::maxAbsError(a, b), 0.05, 1e-6);
    EXPECT_NEAR(metrics::psnr(a, b, 1.0), 20.0 * std::log10(1.0 / 0.05), 1e-4);
    EXPECT_NEAR(metrics::psnr(a, b, 4.0), 20.0 * std::log10(4.0 / 0.05), 1e-4);

    Image8 c = pattern8(32, 24), d = c;
    for (size_t i = 0; i < d.rgba.size(); ++i) d.rgba[i] = uint8_t(d.rgba[i] + 3);
    EXPECT_NEAR(metrics::rmse(c, d), 3.0, 1e-12);
    EXPECT_NEAR(metrics::maxAbsError(c, d), 3.0, 1e-12);
    EXPECT_NEAR(metrics::psnr(c, d), 20.0 * std::log10(255.0 / 3.0), 1e-9);

    // Gaussian noise: the RMSE estimates its standard deviation.
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.0f, 0.02f);
    ImageF n = patternF(128, 128), m = n;
    for (float& v : m.rgba) v += noise(rng);
    EXPECT_NEAR(metrics::rmse(n, m), 0.02, 0.0005);
}

TEST(ImageMetricsTest, SsimFollowsTheFormula) {
    // Uniform images: only the luminance term is left, (2ab + C1) / (a^2 + b^2 + C1).
    ImageF a{16, 16, std::vector<float>(16 * 16 * 4, 0.5f)}, b{16, 16, std::vector<float>(16 * 16 * 4, 0.6f)};
    const double c1 = 0.01 * 0.01;
    const double va = 0.5f, vb = 0.6f;
    EXPECT_NEAR(metrics::ssim(a, b, 1.0), (2 * va * vb + c1) / (va * va + vb * vb + c1), 1e-9);

    const ImageF p = patternF(64, 48);
    const double shift1 = metrics::ssim(p, patternF(64, 48, 1), 1.0);
    const double shift3 = metrics::ssim(p, patternF(64, 48, 3), 1.0);
    EXPECT_LT(shift1, 0.99);
    EXPECT_LT(shift3, shift1);
    EXPECT_GT(shift3, -1.0);
    EXPECT_NEAR(metrics::ssim(patternF(64, 48, 3), p, 1.0), shift3, 1e-12); // symmetric

    // Noise lowers SSIM; a wider dynamic range makes the same noise matter less.
    std::mt19937 rng(11);
    std::normal_distribution<float> noise(0.0f, 0.05f);
    ImageF q = p;
    for (float& v : q.rgba) v += noise(rng);
    EXPECT_LT(metrics::ssim(p, q, 1.0), 0.95);
    EXPECT_GT(metrics::ssim(p, q, 1.0), 0.0);
    EXPECT_NEAR(metrics::ssim(p, q, 1.0), metrics::ssim(p, q, 1.0, {}), 0.0);
}

TEST(ImageMetricsTest, MasksSelectPixels) {
    const ImageF a = patternF(20, 20);
    ImageF b = a;
    std::vector<uint8_t> mask(400, 1);
    for (uint32_t x = 0; x < 20; ++x) {
        b.set(x, 0, {9.0f, 9.0f, 9.0f, 1.0f});
        mask[x] = 0;
    }
    EXPECT_GT(metrics::rmse(a, b), 1.0);
    EXPECT_EQ(metrics::rmse(a, b, mask), 0.0);
    EXPECT_EQ(metrics::maxAbsError(a, b, mask), 0.0);
    EXPECT_TRUE(std::isinf(metrics::psnr(a, b, 1.0, mask)));
    // A window centred on row 5 still reads row 0; only windows centred off the mask drop out.
    std::vector<uint8_t> far(400, 0);
    for (size_t i = 12 * 20; i < 15 * 20; ++i) far[i] = 1;
    EXPECT_NEAR(metrics::ssim(a, b, 1.0, far), 1.0, 1e-12);
    EXPECT_LT(metrics::ssim(a, b, 1.0), 1.0);
}

TEST(ImageMetricsTest, IncomparableInputsGiveNaN) {
    const ImageF a = patternF(20, 20), b = patternF(21, 20);
    EXPECT_TRUE(std::isnan(metrics::rmse(a, b)));
    EXPECT_TRUE(std::isnan(metrics::psnr(a, b, 1.0)));
    EXPECT_TRUE(std::isnan(metrics::ssim(a, b, 1.0)));
    EXPECT_TRUE(std::isnan(metrics::rmse(a, a, std::vector<uint8_t>(10, 1))));  // mask size
    EXPECT_TRUE(std::isnan(metrics::rmse(a, a, std::vector<uint8_t>(400, 0)))); // selects nothing
    const ImageF tiny = patternF(10, 30);
    EXPECT_TRUE(std::isnan(metrics::ssim(tiny, tiny, 1.0))); // smaller than the window
    ImageF broken = a;
    broken.rgba.pop_back();
    EXPECT_TRUE(std::isnan(metrics::maxAbsError(a, broken)));
    EXPECT_TRUE(std::isnan(metrics::shadowMisclassification({1, 0}, {1, 0, 1})));
}

TEST(ImageMetricsTest, ShadowMisclassificationCountsDifferingStates) {
    std::vector<uint8_t> reference(100, 0), test(100, 0), mask(100, 0);
    for (size_t i = 0; i < 100; i += 2) reference[i] = test[i] = 255; // any nonzero is lit
    for (size_t i = 0; i < 50; ++i) mask[i] = 1;
    test[0] = 1;  // still lit
    test[3] = 1;  // shadowed -> lit, inside the mask
    test[10] = 0; // lit -> shadowed, inside the mask
    test[61] = 7; // outside the mask
    test[90] = 0; // outside the mask
    EXPECT_NEAR(metrics::shadowMisclassification(reference, test), 4.0 / 100.0, 1e-15);
    EXPECT_NEAR(metrics::shadowMisclassification(reference, test, mask), 2.0 / 50.0, 1e-15);
    EXPECT_EQ(metrics::shadowMisclassification(reference, reference, mask), 0.0);
}

} // namespace
} // namespace penumbra
