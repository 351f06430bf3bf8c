// SPDX-License-Identifier: MIT
#pragma once
// Distant light from every direction (the sky) as a latitude-longitude radiance table, for the
// path tracer: escaped rays read it, next-event estimation samples it.
//
// Table: row r (0 = top) spans polar angle theta in [r, r+1] * pi / height from +Y (world up),
// column c spans azimuth phi in [c, c+1] * 2 pi / width, phi = atan2(z, x). Texel values are
// radiance at texel centres; radiance() interpolates them bilinearly (phi wraps, theta clamps).
//
// Sampling: a texel with probability proportional to its weight (the largest channel over it and
// its eight neighbours, so every direction where the bilinear radiance is not 0 has pdf > 0, times
// the texel's solid angle, plus a small floor), then uniformly in solid angle inside it (uniform
// in cos theta and phi). pdf() is that density in solid angle, exactly; it integrates to 1.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra {

struct EnvironmentSample {
    glm::vec3 direction{0.0f, 1.0f, 0.0f}; // unit, world
    glm::vec3 radiance{0.0f};              // radiance(direction)
    float pdf = 0.0f;                      // solid-angle density, pdf(direction)
};

class EnvironmentMap {
public:
    // `texels`: width * height values, row-major, row 0 at the zenith. Negative or non-finite
    // values become 0. width >= 1, height >= 1 (an empty table is a black 1 x 1 one).
    EnvironmentMap(uint32_t width, uint32_t height, std::vector<glm::vec3> texels);

    uint32_t width() const { return mWidth; }
    uint32_t height() const { return mHeight; }
    const std::vector<glm::vec3>& texels() const { return mTexels; }
    // FNV-1a of the size and texel bits: the reference cache's key for this sky.
    uint64_t hash() const { return mHash; }

    glm::vec3 radiance(glm::vec3 direction) const;
    EnvironmentSample sample(glm::vec2 u) const;
    float pdf(glm::vec3 direction) const;

    // Texel centre direction, the texel's probability and its solid angle (tests, builders).
    static glm::vec3 texelDirection(uint32_t x, uint32_t y, uint32_t width, uint32_t height);
    double texelProbability(uint32_t x, uint32_t y) const;
    double texelSolidAngle(uint32_t y) const;
    // Which texel a direction falls in.
    void texelOf(glm::vec3 direction, uint32_t& x, uint32_t& y) const;

private:
    uint32_t mWidth = 1, mHeight = 1;
    std::vector<glm::vec3> mTexels;
    std::vector<double> mCosTop;      // cos theta at the top of each row, height + 1 entries
    std::vector<float> mRowCdf;       // height + 1 entries, 0 .. 1
    std::vector<float> mColumnCdf;    // per row, width + 1 entries, 0 .. 1
    std::vector<double> mProbability; // per texel
    uint64_t mHash = 0;
};

} // namespace penumbra
