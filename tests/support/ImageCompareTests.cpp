// SPDX-License-Identifier: MIT
#include "support/ImageCompare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace penumbra {
namespace {

Image8 makeSolid(uint32_t width, uint32_t height, uint8_t r, uint8_t g, uint8_t b) {
    Image8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = r;
        image.rgba[i + 1] = g;
        image.rgba[i + 2] = b;
        image.rgba[i + 3] = 255;
    }
    return image;
}

ImageF makeSolidF(uint32_t width, uint32_t height, glm::vec4 value) {
    ImageF image{width, height, std::vector<float>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) image.set(x, y, value);
    return image;
}

TEST(ImageCompareTest, IdenticalImagesMatchExactly) {
    Image8 image = makeSolid(4, 4, 10, 20, 30);
    CompareResult result = compareImages(image, image, 0);
    EXPECT_FALSE(result.sizeMismatch);
    EXPECT_DOUBLE_EQ(result.fractionWithin, 1.0);
    EXPECT_EQ(result.maxChannelDiff, 0);
    EXPECT_EQ(result.pixelsOver, 0u);
}

TEST(ImageCompareTest, OnePixelOffByThreeExceedsToleranceTwo) {
    Image8 expected = makeSolid(4, 4, 100, 100, 100);
    Image8 actual = expected;
    actual.pixel(2, 1)[1] = 103;
    CompareResult result = compareImages(actual, expected, 2);
    EXPECT_FALSE(result.sizeMismatch);
    EXPECT_EQ(result.pixelsOver, 1u);
    EXPECT_EQ(result.maxChannelDiff, 3);
    EXPECT_DOUBLE_EQ(result.fractionWithin, 15.0 / 16.0);

    CompareResult lenient = compareImages(actual, expected, 3);
    EXPECT_EQ(lenient.pixelsOver, 0u);
    EXPECT_DOUBLE_EQ(lenient.fractionWithin, 1.0);
}

TEST(ImageCompareTest, AlphaIsIgnored) {
    Image8 expected = makeSolid(2, 2, 50, 60, 70);
    Image8 actual = expected;
    actual.pixel(0, 0)[3] = 0;
    CompareResult result = compareImages(actual, expected, 0);
    EXPECT_EQ(result.pixelsOver, 0u);
    EXPECT_EQ(result.maxChannelDiff, 0);
}

TEST(ImageCompareTest, SizeMismatchIsReported) {
    CompareResult result = compareImages(makeSolid(4, 4, 0, 0, 0), makeSolid(4, 3, 0, 0, 0), 255);
    EXPECT_TRUE(result.sizeMismatch);
    EXPECT_DOUBLE_EQ(result.fractionWithin, 0.0);

    Image8 malformed = makeSolid(4, 4, 0, 0, 0);
    malformed.rgba.resize(8);
    EXPECT_TRUE(compareImages(malformed, makeSolid(4, 4, 0, 0, 0), 255).sizeMismatch);
}

TEST(ImageCompareTest, DiffImageMarksOnlyTheDifferingPixelInRed) {
    Image8 expected = makeSolid(3, 3, 200, 100, 50);
    Image8 actual = expected;
    actual.pixel(1, 2)[0] = 170; // differs by 30
    Image8 diff = makeDiffImage(actual, expected, 2);
    ASSERT_EQ(diff.width, 3u);
    ASSERT_EQ(diff.height, 3u);
    for (uint32_t y = 0; y < 3; ++y) {
        for (uint32_t x = 0; x < 3; ++x) {
            const uint8_t* p = diff.pixel(x, y);
            EXPECT_EQ(p[3], 255);
            if (x == 1 && y == 2) {
                EXPECT_EQ(p[0], 128 + 30);
                EXPECT_EQ(p[1], 0);
                EXPECT_EQ(p[2], 0);
            } else {
                EXPECT_EQ(p[0], p[1]) << x << "," << y;
                EXPECT_EQ(p[1], p[2]) << x << "," << y;
            }
        }
    }
}

TEST(ImageCompareTest, LargerDifferencesAreBrighterRed) {
    Image8 expected = makeSolid(2, 1, 0, 0, 0);
    Image8 actual = expected;
    actual.pixel(0, 0)[2] = 10;
    actual.pixel(1, 0)[2] = 200;
    Image8 diff = makeDiffImage(actual, expected, 0);
    EXPECT_LT(diff.pixel(0, 0)[0], diff.pixel(1, 0)[0]);
    EXPECT_EQ(diff.pixel(1, 0)[0], 255);
}

TEST(ImageCompareTest, DiffImageOfMismatchedSizesCoversBoth) {
    Image8 diff = makeDiffImage(makeSolid(2, 3, 9, 9, 9), makeSolid(3, 2, 9, 9, 9), 0);
    ASSERT_EQ(diff.width, 3u);
    ASSERT_EQ(diff.height, 3u);
    EXPECT_EQ(diff.pixel(0, 0)[1], diff.pixel(0, 0)[0]); // in both: grey
    EXPECT_EQ(diff.pixel(2, 0)[0], 255);                 // only in expected
    EXPECT_EQ(diff.pixel(2, 0)[1], 0);
    EXPECT_EQ(diff.pixel(0, 2)[0], 255); // only in actual
}

TEST(ImageCompareTest, RmseOverRgb) {
    ImageF a = makeSolidF(2, 2, {0.5f, 0.5f, 0.5f, 1.0f});
    EXPECT_DOUBLE_EQ(rmse(a, a), 0.0);
    ImageF b = a;
    b.set(0, 0, {0.5f, 0.5f, 1.5f, 0.0f}); // one channel off by 1 out of 12; alpha ignored
    EXPECT_NEAR(rmse(a, b), std::sqrt(1.0 / 12.0), 1e-12);
    EXPECT_TRUE(std::isinf(rmse(a, makeSolidF(2, 1, glm::vec4(0.0f)))));
}

} // namespace
} // namespace penumbra
