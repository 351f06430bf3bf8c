// SPDX-License-Identifier: MIT
#include "reference/EnvironmentMap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;
// Every texel keeps at least this share of the mean weight per steradian, so black regions of a
// bright sky are still sampled now and then (and a sky of zeros samples uniformly).
constexpr double kWeightFloor = 1e-3;

uint64_t fnv(uint64_t h, const void* data, size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ b[i]) * 0x100000001B3ull;
    return h;
}

float maxChannel(glm::vec3 v) { return std::max({v.x, v.y, v.z}); }

// Index of the piece of a cdf (count + 1 entries, cdf[0] = 0, cdf[count] = 1) that holds u in
// [0, 1), and u's place inside it in [0, 1).
uint32_t findPiece(const float* cdf, uint32_t count, float u, float& within) {
    const float* p = std::upper_bound(cdf, cdf + count + 1, u);
    uint32_t i = uint32_t(std::clamp<ptrdiff_t>(p - cdf - 1, 0, ptrdiff_t(count) - 1));
    // Skip zero-width pieces at the end (u rounding onto cdf[count]).
    while (i > 0 && !(cdf[i + 1] > cdf[i])) --i;
    const float width = cdf[i + 1] - cdf[i];
    within = width > 0.0f ? std::clamp((u - cdf[i]) / width, 0.0f, std::nextafter(1.0f, 0.0f)) : 0.5f;
    return i;
}

} // namespace

EnvironmentMap::EnvironmentMap(uint32_t width, uint32_t height, std::vector<glm::vec3> texels)
    : mWidth(std::max(width, 1u)), mHeight(std::max(height, 1u)), mTexels(std::move(texels)) {
    const size_t count = size_t(mWidth) * mHeight;
    if (width == 0 || height == 0 || mTexels.size() != count) mTexels.assign(count, glm::vec3(0.0f));
    for (glm::vec3& t : mTexels)
        for (int k = 0; k < 3; ++k)
            if (!(std::isfinite(t[k]) && t[k] > 0.0f)) t[k] = 0.0f;

    mCosTop.resize(mHeight + 1);
    for (uint32_t y = 0; y <= mHeight; ++y) mCosTop[y] = std::cos(kPiD * double(y) / mHeight);
    mCosTop[0] = 1.0;
    mCosTop[mHeight] = -1.0;

    // Weights: the largest channel over the texel's bilinear support (itself and its neighbours).
    std::vector<double> weight(count, 0.0);
    double total = 0.0;
    for (uint32_t y = 0; y < mHeight; ++y) {
        const double solidAngle = texelSolidAngle(y);
        for (uint32_t x = 0; x < mWidth; ++x) {
            float m = 0.0f;
            for (int dy = -1; dy <= 1; ++dy) {
                const uint32_t yy = uint32_t(std::clamp(int(y) + dy, 0, int(mHeight) - 1));
                for (int dx = -1; dx <= 1; ++dx) {
                    const uint32_t xx = uint32_t((int(x) + dx + int(mWidth)) % int(mWidth));
                    m = std::max(m, maxChannel(mTexels[size_t(yy) * mWidth + xx]));
                }
            }
            weight[size_t(y) * mWidth + x] = double(m) * solidAngle;
            total += double(m) * solidAngle;
        }
    }
    const double floorPerSr = total > 0.0 ? kWeightFloor * total / (4.0 * kPiD) : 1.0;
    for (uint32_t y = 0; y < mHeight; ++y)
        for (uint32_t x = 0; x < mWidth; ++x) weight[size_t(y) * mWidth + x] += floorPerSr * texelSolidAngle(y);

    // Cdfs in double, stored in float; the probabilities are the stored cdfs' differences, so
    // pdf() is exactly the density sample() draws from.
    mRowCdf.assign(mHeight + 1, 0.0f);
    mColumnCdf.assign(size_t(mHeight) * (mWidth + 1), 0.0f);
    std::vector<double> rowSum(mHeight, 0.0);
    double all = 0.0;
    for (uint32_t y = 0; y < mHeight; ++y) {
        double running = 0.0;
        for (uint32_t x = 0; x < mWidth; ++x) running += weight[size_t(y) * mWidth + x];
        rowSum[y] = running;
        all += running;
        float* cdf = &mColumnCdf[size_t(y) * (mWidth + 1)];
        double partial = 0.0;
        for (uint32_t x = 0; x < mWidth; ++x) {
            partial += weight[size_t(y) * mWidth + x];
            cdf[x + 1] = float(partial / running);
        }
        cdf[mWidth] = 1.0f;
    }
    double partial = 0.0;
    for (uint32_t y = 0; y < mHeight; ++y) {
        partial += rowSum[y];
        mRowCdf[y + 1] = float(partial / all);
    }
    mRowCdf[mHeight] = 1.0f;
    mProbability.assign(count, 0.0);
    for (uint32_t y = 0; y < mHeight; ++y) {
        const double row = double(mRowCdf[y + 1]) - double(mRowCdf[y]);
        const float* cdf = &mColumnCdf[size_t(y) * (mWidth + 1)];
        for (uint32_t x = 0; x < mWidth; ++x) mProbability[size_t(y) * mWidth + x] = row * (double(cdf[x + 1]) - double(cdf[x]));
    }

    uint64_t h = 0xCBF29CE484222325ull;
    h = fnv(h, &mWidth, sizeof(mWidth));
    h = fnv(h, &mHeight, sizeof(mHeight));
    h = fnv(h, mTexels.data(), mTexels.size() * sizeof(glm::vec3));
    mHash = h;
}

double EnvironmentMap::texelSolidAngle(uint32_t y) const {
    return 2.0 * kPiD / mWidth * (mCosTop[y] - mCosTop[y + 1]);
}

double EnvironmentMap::texelProbability(uint32_t x, uint32_t y) const { return mProbability[size_t(y) * mWidth + x]; }

glm::vec3 EnvironmentMap::texelDirection(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    const double theta = kPiD * (y + 0.5) / height, phi = 2.0 * kPiD * (x + 0.5) / width;
    return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
}

void EnvironmentMap::texelOf(glm::vec3 d, uint32_t& x, uint32_t& y) const {
    const double theta = std::acos(std::clamp(double(d.y), -1.0, 1.0));
    double phi = std::atan2(double(d.z), double(d.x));
    if (phi < 0.0) phi += 2.0 * kPiD;
    y = uint32_t(std::min(double(mHeight - 1), std::floor(theta / kPiD * mHeight)));
    x = uint32_t(std::min(double(mWidth - 1), std::floor(phi / (2.0 * kPiD) * mWidth)));
}

glm::vec3 EnvironmentMap::radiance(glm::vec3 d) const {
    const float theta = std::acos(std::clamp(d.y, -1.0f, 1.0f));
    float phi = std::atan2(d.z, d.x);
    if (phi < 0.0f) phi += 2.0f * float(kPiD);
    const float fx = phi / (2.0f * float(kPiD)) * float(mWidth) - 0.5f;
    const float fy = std::clamp(theta / float(kPiD) * float(mHeight) - 0.5f, 0.0f, float(mHeight - 1));
    const float x0f = std::floor(fx), y0f = std::floor(fy);
    const float tx = fx - x0f, ty = fy - y0f;
    const int w = int(mWidth);
    const uint32_t x0 = uint32_t(((int(x0f) % w) + w) % w), x1 = (x0 + 1) % mWidth;
    const uint32_t y0 = uint32_t(y0f), y1 = std::min(y0 + 1, mHeight - 1);
    const auto at = [&](uint32_t x, uint32_t y) { return mTexels[size_t(y) * mWidth + x]; };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), tx), glm::mix(at(x0, y1), at(x1, y1), tx), ty);
}

EnvironmentSample EnvironmentMap::sample(glm::vec2 u) const {
    float inRow = 0.0f, inColumn = 0.0f;
    const uint32_t y = findPiece(mRowCdf.data(), mHeight, u.y, inRow);
    const uint32_t x = findPiece(&mColumnCdf[size_t(y) * (mWidth + 1)], mWidth, u.x, inColumn);
    const double cosTheta = mCosTop[y] + double(inRow) * (mCosTop[y + 1] - mCosTop[y]);
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const double phi = 2.0 * kPiD * (double(x) + double(inColumn)) / mWidth;
    EnvironmentSample s;
    s.direction = glm::vec3(sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi));
    s.radiance = radiance(s.direction);
    s.pdf = float(texelProbability(x, y) / texelSolidAngle(y));
    return s;
}

float EnvironmentMap::pdf(glm::vec3 d) const {
    uint32_t x = 0, y = 0;
    texelOf(d, x, y);
    return float(texelProbability(x, y) / texelSolidAngle(y));
}

} // namespace penumbra
