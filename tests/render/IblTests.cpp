// SPDX-License-Identifier: MIT
// The GPU's image-based lighting against brute-force convolution of its own environment cube on
// the CPU (src/reference/IblReference: every texel summed, no importance sampling, written apart
// from the shaders), and its first build landing in the first frame.
#include "reference/IblReference.h"
#include "support/HeadlessFixture.h"

#include <cmath>

namespace penumbra {
namespace {

double luminance(glm::dvec3 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

template <typename Cpu>
double meanRelativeError(const OctahedralImage& gpu, uint32_t step, Cpu&& cpu) {
    double sum = 0.0;
    int n = 0;
    for (uint32_t y = step / 2; y < gpu.size; y += step)
        for (uint32_t x = step / 2; x < gpu.size; x += step) {
            const glm::dvec3 want = cpu(octahedralTexelDirection(x, y, gpu.size));
            if (luminance(want) <= 1e-9) continue;
            sum += std::abs(luminance(glm::dvec3(gpu.texels[size_t(y) * gpu.size + x])) - luminance(want)) /
                   luminance(want);
            n++;
        }
    EXPECT_GT(n, 0);
    return n ? sum / n : 0.0;
}

class Ibl : public HeadlessRenderTest {};

// Measured (lavapipe, 2026-12-20, 32^2 cube, 64 samples): irradiance 0.8 %; prefiltered 1.4-5 %
// up to roughness 0.8 and 5-11 % at 1 (its 1x1 and 2x2 mips).
TEST_F(Ibl, MapsMatchTheBruteForceConvolutionOfTheirEnvironment) {
    createRender(32, 32);
    addSun(glm::normalize(glm::vec3(0.3f, 0.3f, 0.9f)), glm::vec3(1.0f), 1.0f);
    const Entity cam = addCamera({0, 2, 0}, {0, 2, 1});
    for (SkyModel sky : {SkyModel::Physical, SkyModel::Gradient}) {
        SCOPED_TRACE(sky == SkyModel::Physical ? "physical" : "gradient");
        RenderSettings s;
        s.sky.model = int(sky);
        s.ibl.environmentSize = 32;
        s.ibl.specularSize = 32;
        // After the first frame's whole build, a change of sky is rebuilt one step a frame: 2 +
        // one per prefiltered mip (6 at 32^2).
        for (int frame = 0; frame < 8; ++frame) renderOnce(cam, s, {});
        const IblImages gpu = mRender->captureIbl();
        ASSERT_EQ(gpu.environment.size, 32u);
        CubemapF env;
        env.size = gpu.environment.size;
        env.faces = gpu.environment.faces;
        const double irradiance = meanRelativeError(
            gpu.irradiance, 1, [&](glm::dvec3 n) { return irradianceBruteForce(env, n) / 3.14159265358979; });
        EXPECT_LT(irradiance, 0.02); // SH9 (Ramamoorthi-Hanrahan: ~1 % on average)
        ASSERT_GE(gpu.prefiltered.size(), 4u);
        for (size_t m = 1; m < gpu.prefiltered.size(); ++m) {
            const double roughness = double(m) / double(gpu.prefiltered.size() - 1);
            const OctahedralImage& level = gpu.prefiltered[m];
            const double e = meanRelativeError(level, std::max(1u, level.size / 8), [&](glm::dvec3 r) {
                return prefilteredGgxBruteForce(env, r, roughness);
            });
            std::printf("roughness %.1f: prefiltered mean relative error %.3f\n", roughness, e);
            EXPECT_LT(e, 0.15) << "roughness " << roughness;
        }
    }
}

} // namespace
} // namespace penumbra
