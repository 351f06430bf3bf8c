// SPDX-License-Identifier: MIT
// The brute-force IBL reference against closed forms and independent quadratures: the cube's
// geometry (directions, solid angles, face selection), uniform environments (every integral
// known exactly), a half sky with a closed-form irradiance, band-limited environments for SH9,
// and a bright disc under the prefilter. Measured errors are printed for docs/ibl-reference.md.
#include "reference/IblReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace penumbra {
namespace {

constexpr double kPi = std::numbers::pi;

const std::array<glm::dvec3, 6> kAxes{glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0),
                                      glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1),  glm::dvec3(0, 0, -1)};

std::vector<glm::dvec3> testDirections() {
    std::vector<glm::dvec3> d(kAxes.begin(), kAxes.end());
    for (glm::dvec3 v : {glm::dvec3(1, 2, 3), glm::dvec3(-0.3, 0.9, 0.1), glm::dvec3(0.7, -0.2, -0.6),
                         glm::dvec3(-1, -1, 1), glm::dvec3(0.05, 0.02, -1)})
        d.push_back(glm::normalize(v));
    return d;
}

// The lobe written again for the tests, integrated over l directly: a midpoint rule in
// (cos theta_l, phi), independent of the library's half-vector quadrature.
double whiteMetalAlbedo(double nv, double roughness, int steps) {
    const double a = roughness * roughness, a2 = a * a;
    const glm::dvec3 n{0, 0, 1}, v{std::sqrt(1.0 - nv * nv), 0, nv};
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double c = (i + 0.5) / steps, s = std::sqrt(1.0 - c * c);
        for (int k = 0; k < 2 * steps; ++k) {
            const double phi = kPi * (k + 0.5) / steps;
            const glm::dvec3 l{s * std::cos(phi), s * std::sin(phi), c};
            const glm::dvec3 h = glm::normalize(v + l);
            const double q = h.z * h.z * (a2 - 1.0) + 1.0;
            const double d = a2 / (kPi * q * q);
            const double vis = 0.5 / (c * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(c * c * (1 - a2) + a2));
            sum += d * vis * c;
        }
    }
    return sum * (1.0 / steps) * (kPi / steps);
}

// Irradiance under L = max(w.y, 0) at a normal at angle theta from +y: the integral of two
// clamped cosines whose axes are theta apart, (2/3) ((pi - theta) cos theta + sin theta).
double halfSkyIrradiance(double theta) {
    return 2.0 / 3.0 * ((kPi - theta) * std::cos(theta) + std::sin(theta));
}

glm::dvec3 normalAtAngleFromY(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

TEST(IblReference, TexelDirectionsAreUnitAndFaceCentresAreTheirAxes) {
    for (uint32_t size : {1u, 4u, 17u}) {
        for (uint32_t f = 0; f < 6; ++f) {
            glm::dvec3 centre{0.0};
            for (uint32_t j = 0; j < size; ++j)
                for (uint32_t i = 0; i < size; ++i) {
                    const glm::dvec3 d = cubeTexelDirection(f, i, j, size);
                    EXPECT_NEAR(glm::length(d), 1.0, 1e-14);
                    const glm::dvec3 a = glm::abs(d);
                    EXPECT_GE(glm::dot(d, kAxes[f]), std::max({a.x, a.y, a.z}) - 1e-15); // f is d's major axis
                    centre += d;
                }
            const glm::dvec3 mean = glm::normalize(centre);
            EXPECT_NEAR(glm::length(mean - kAxes[f]), 0.0, 1e-14) << "face " << f << " size " << size;
            if (size % 2 == 1) {
                EXPECT_NEAR(glm::length(cubeTexelDirection(f, size / 2, size / 2, size) - kAxes[f]), 0.0, 1e-15);
            }
        }
    }
    // The table's corners: texel (0, 0) is at s = t = -1 (its centre tends there as size grows).
    const std::array<glm::dvec3, 6> corner00{glm::dvec3(1, 1, 1),   glm::dvec3(-1, 1, -1), glm::dvec3(-1, 1, -1),
                                             glm::dvec3(-1, -1, 1), glm::dvec3(-1, 1, 1),  glm::dvec3(1, 1, -1)};
    for (uint32_t f = 0; f < 6; ++f)
        EXPECT_NEAR(glm::length(cubeTexelDirection(f, 0, 0, 4096) - glm::normalize(corner00[f])), 0.0, 1e-3)
            << "face " << f;
}

TEST(IblReference, SolidAnglesSumToFourPi) {
    for (uint32_t size : {1u, 3u, 16u, 64u, 256u}) {
        double sum = 0.0;
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i) sum += 6.0 * cubeTexelSolidAngle(i, j, size);
        EXPECT_NEAR(sum, 4.0 * kPi, 1e-9) << "size " << size;
    }
    // Small texels: the area (2 / size)^2 seen at distance |p| and cosine 1 / |p|.
    const uint32_t size = 512;
    for (uint32_t i : {0u, 100u, 255u}) {
        const glm::dvec3 d = cubeTexelDirection(4, i, 37, size);
        const double approx = (2.0 / size) * (2.0 / size) * std::pow(d.z, 3.0);
        EXPECT_NEAR(cubeTexelSolidAngle(i, 37, size) / approx, 1.0, 1e-4);
    }
}

TEST(IblReference, NearestSampleFindsEveryTexelFromItsDirection) {
    const uint32_t size = 16;
    CubemapF cube;
    cube.size = size;
    for (uint32_t f = 0; f < 6; ++f)
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i) cube.faces[f].push_back(glm::vec3(float(f), float(i), float(j)));
    for (uint32_t f = 0; f < 6; ++f)
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i) {
                const glm::dvec3 d = cubeTexelDirection(f, i, j, size);
                EXPECT_EQ(sampleCubeNearest(cube, d), glm::dvec3(f, i, j));
                EXPECT_EQ(sampleCubeNearest(cube, 3.5 * d), glm::dvec3(f, i, j));
            }
}

TEST(IblReference, UniformEnvironmentIntegratesExactly) {
    const glm::vec3 radiance{0.5f, 1.0f, 2.0f};
    const glm::dvec3 l{radiance};
    for (uint32_t size : {16u, 32u}) {
        const CubemapF cube = makeCubemap(size, [&](glm::dvec3) { return radiance; });
        const std::array<glm::dvec3, 9> sh = projectSh9(cube);
        for (glm::dvec3 n : testDirections()) {
            const glm::dvec3 e = irradianceBruteForce(cube, n);
            const glm::dvec3 eSh = sh9Irradiance(sh, n);
            for (int c = 0; c < 3; ++c) {
                // A texel straddling n's horizon counts whole or not at all.
                EXPECT_NEAR(e[c] / (kPi * l[c]), 1.0, 4.0 / (size * size)) << "size " << size;
                EXPECT_NEAR(eSh[c] / (kPi * l[c]), 1.0, 1e-12);
            }
            for (double roughness : {0.045, 0.2, 0.5, 1.0}) {
                const glm::dvec3 p = prefilteredGgxBruteForce(cube, n, roughness);
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], l[c], 1e-12 * l[c]);
            }
        }
    }
}

TEST(IblReference, WhiteMetalUnderAUniformSkyReflectsItsDirectionalAlbedo) {
    // Closed form at roughness 1 (D = 1 / pi, V = 0.5 / (NL + NV)): E(mu) = 1 - mu ln((1 + mu) / mu).
    for (double mu : {1.0, 0.5, 0.2}) EXPECT_NEAR(whiteMetalAlbedo(mu, 1.0, 512), 1.0 - mu * std::log((1 + mu) / mu), 1e-5);
    EXPECT_NEAR(whiteMetalAlbedo(1.0, 1.0, 512), 0.3069, 1e-4);
    EXPECT_NEAR(whiteMetalAlbedo(0.5, 0.5, 512), 0.857, 2e-3);

    const CubemapF cube = makeCubemap(32, [](glm::dvec3) { return glm::vec3(1.0f); });
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.8, -0.2));
    const glm::dvec3 t = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1)));
    std::printf("white metal, uniform sky, cube 32: roughness  mu  quadrature  ggxSpecularAlbedo  brute force\n");
    for (double roughness : {0.4, 0.5, 0.7, 1.0})
        for (double mu : {1.0, 0.5, 0.2}) {
            const glm::dvec3 v = mu * n + std::sqrt(1.0 - mu * mu) * t;
            const double expected = whiteMetalAlbedo(mu, roughness, 1024);
            const double albedo = ggxSpecularAlbedo(mu, glm::dvec3(1.0), roughness).x;
            const glm::dvec3 brute = specularReflectionBruteForce(cube, n, v, glm::dvec3(1.0), roughness);
            std::printf("  %.2f %.2f  %.5f  %.5f  %.5f\n", roughness, mu, expected, albedo, brute.x);
            EXPECT_NEAR(albedo, expected, 2e-4 * expected);
            EXPECT_NEAR(brute.x, expected, 5e-3 * expected) << "roughness " << roughness << " mu " << mu;
            EXPECT_EQ(brute.x, brute.y);
        }
    // How well the texel sum resolves narrower lobes, at alpha = k / size (printed for
    // docs/ibl-reference.md; k < 2 is below the resolved range and only printed).
    for (uint32_t size : {16u, 32u, 64u}) {
        const CubemapF c = makeCubemap(size, [](glm::dvec3) { return glm::vec3(1.0f); });
        std::printf("cube %2u, texel sum / albedo at mu 1 and 0.5:", size);
        for (double k : {1.0, 1.5, 2.0, 3.0}) {
            const double roughness = std::sqrt(1.001 * k / size);
            const glm::dvec3 v = 0.5 * n + std::sqrt(0.75) * t;
            double ratio[2] = {0.0, 0.0};
            int m = 0;
            for (glm::dvec3 view : {n, v}) {
                const double mu = glm::dot(n, view);
                glm::dvec3 sum{0.0}; // the texel sum, above the threshold or not
                for (uint32_t f = 0; f < 6; ++f)
                    for (uint32_t j = 0; j < size; ++j)
                        for (uint32_t i = 0; i < size; ++i) {
                            const glm::dvec3 l = cubeTexelDirection(f, i, j, size);
                            const glm::dvec3 h = glm::normalize(view + l);
                            const double nl = glm::dot(n, l), a2 = std::pow(roughness, 4.0);
                            if (nl <= 0.0) continue;
                            const double q = glm::dot(n, h) * glm::dot(n, h) * (a2 - 1.0) + 1.0;
                            const double vis = 0.5 / (nl * std::sqrt(mu * mu * (1 - a2) + a2) +
                                                      mu * std::sqrt(nl * nl * (1 - a2) + a2));
                            sum += glm::dvec3(a2 / (kPi * q * q) * vis * nl * cubeTexelSolidAngle(i, j, size));
                        }
                ratio[m++] = sum.x / ggxSpecularAlbedo(mu, glm::dvec3(1.0), roughness).x;
                if (k >= kIblSpecularMinAlphaTexels) {
                    EXPECT_NEAR(specularReflectionBruteForce(c, n, view, glm::dvec3(1.0), roughness).x /
                                    ggxSpecularAlbedo(mu, glm::dvec3(1.0), roughness).x,
                                1.0, 3e-3)
                        << "size " << size << " k " << k;
                }
            }
            std::printf("  k %.1f (r %.3f): %.4f %.4f", k, roughness, ratio[0], ratio[1]);
        }
        std::printf("\n");
    }
    // Below the resolved range: the nearest texel times the albedo.
    const glm::dvec3 mirror = specularReflectionBruteForce(cube, n, n, glm::dvec3(1.0), 0.2);
    EXPECT_NEAR(mirror.x, ggxSpecularAlbedo(1.0, glm::dvec3(1.0), 0.2).x, 1e-12);
    const glm::dvec3 r = glm::normalize(glm::dvec3(0.3, -0.4, 0.5));
    EXPECT_EQ(prefilteredGgxBruteForce(cube, r, 0.1), sampleCubeNearest(cube, r));
}

TEST(IblReference, HalfSkyIrradianceMatchesItsClosedForm) {
    // The closed form against a dense quadrature of its definition first.
    for (double theta : {0.3, 1.1, 2.0}) {
        const glm::dvec3 n = normalAtAngleFromY(theta, 0.4);
        constexpr int kSteps = 1000;
        double sum = 0.0;
        for (int i = 0; i < kSteps; ++i) {
            const double c = (i + 0.5) / kSteps, s = std::sqrt(1.0 - c * c); // c = w.y > 0
            for (int k = 0; k < 2 * kSteps; ++k) {
                const double phi = kPi * (k + 0.5) / kSteps;
                sum += c * std::max(glm::dot(n, glm::dvec3(s * std::cos(phi), c, s * std::sin(phi))), 0.0);
            }
        }
        EXPECT_NEAR(sum / kSteps * kPi / kSteps, halfSkyIrradiance(theta), 1e-5);
    }

    const CubemapF cube = makeCubemap(32, [](glm::dvec3 w) { return glm::vec3(float(std::max(w.y, 0.0))); });
    const std::array<glm::dvec3, 9> sh = projectSh9(cube);
    double sumError = 0.0, sumE = 0.0, maxError = 0.0, worstUpper = 0.0, worstLower = 0.0;
    int count = 0;
    for (int a = 0; a <= 12; ++a) {
        const double theta = kPi * a / 12;
        const double expected = halfSkyIrradiance(theta);
        for (double phi : {0.0, 0.7, 2.1, 4.0}) {
            const glm::dvec3 n = normalAtAngleFromY(theta, phi);
            const double brute = irradianceBruteForce(cube, n).x;
            const double viaSh = sh9Irradiance(sh, n).x;
            // Below the horizon E falls to 0 and the texels cut by both horizons (n's and the
            // sky's) dominate what is left: there, the error is bounded against E(90 deg).
            if (theta <= kPi / 2 + 1e-9) {
                EXPECT_NEAR(brute / expected, 1.0, 1e-3) << "theta " << theta << " phi " << phi;
                worstUpper = std::max(worstUpper, std::abs(brute / expected - 1.0));
            } else {
                EXPECT_NEAR(brute, expected, 1e-3 * halfSkyIrradiance(kPi / 2)) << "theta " << theta;
                worstLower = std::max(worstLower, std::abs(brute - expected) / halfSkyIrradiance(kPi / 2));
            }
            sumError += std::abs(viaSh - expected);
            sumE += expected;
            maxError = std::max(maxError, std::abs(viaSh - expected));
            ++count;
        }
    }
    std::printf("half sky, cube 32, brute force: worst relative error %.2e above the horizon, worst error below it "
                "%.2e of E(90 deg)\n",
                worstUpper, worstLower);
    const double peak = halfSkyIrradiance(0.0);
    std::printf("half sky, SH9 irradiance: mean |error| %.2f %% of the mean, max |error| %.2f %% of the peak\n",
                100.0 * sumError / sumE, 100.0 * maxError / peak);
    EXPECT_LT(sumError / sumE, 0.03);
    EXPECT_LT(maxError / peak, 0.09);
}

TEST(IblReference, Sh9ReproducesABandLimitedEnvironment) {
    const std::array<double, 9> c{1.0, 0.3, -0.2, 0.25, 0.1, -0.15, 0.2, 0.05, -0.1};
    const auto radiance = [&](glm::dvec3 w) {
        const std::array<double, 9> y = sh9Basis(w);
        double sum = 0.0;
        for (size_t k = 0; k < 9; ++k) sum += c[k] * y[k];
        return glm::vec3(float(sum));
    };
    const CubemapF cube = makeCubemap(32, radiance);
    const std::array<glm::dvec3, 9> sh = projectSh9(cube);
    double worst = 0.0;
    for (size_t k = 0; k < 9; ++k) worst = std::max(worst, std::abs(sh[k].x - c[k]));
    std::printf("band-limited environment, cube 32: worst SH9 coefficient error %.2e\n", worst);
    EXPECT_LT(worst, 2e-3);
    // Irradiance is the clamped-cosine convolution, diagonal in SH: for a band-limited
    // environment the SH9 formula is exact, and the brute force must agree.
    for (glm::dvec3 n : testDirections()) {
        const std::array<double, 9> y = sh9Basis(n);
        const std::array<double, 9> a{kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4,
                                      kPi / 4, kPi / 4, kPi / 4, kPi / 4};
        double exact = 0.0;
        for (size_t k = 0; k < 9; ++k) exact += a[k] * c[k] * y[k];
        EXPECT_NEAR(sh9Irradiance(sh, n).x, exact, 5e-3);
        EXPECT_NEAR(irradianceBruteForce(cube, n).x, exact, 5e-3);
    }
}

TEST(IblReference, PrefilteredDiscWidensWithRoughnessAndKeepsItsEnergy) {
    const uint32_t size = 24;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3));
    const double cosRadius = std::cos(10.0 * kPi / 180.0);
    const CubemapF cube = makeCubemap(size, [&](glm::dvec3 w) { return glm::vec3(glm::dot(w, axis) > cosRadius ? 10.0f : 0.0f); });
    double total = 0.0;
    for (uint32_t f = 0; f < 6; ++f)
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i)
                total += cube.faces[f][j * size + i].x * cubeTexelSolidAngle(i, j, size);

    const glm::dvec3 side = glm::normalize(glm::cross(axis, glm::dvec3(0, 0, 1)));
    const auto at = [&](double degrees) {
        const double a = degrees * kPi / 180.0;
        return std::cos(a) * axis + std::sin(a) * side;
    };
    double lastPeak = 1e30, lastWidth = 0.0;
    for (double roughness : {0.3, 0.5, 0.7, 1.0}) {
        double mean = 0.0;
        for (uint32_t f = 0; f < 6; ++f)
            for (uint32_t j = 0; j < size; ++j)
                for (uint32_t i = 0; i < size; ++i)
                    mean += prefilteredGgxBruteForce(cube, cubeTexelDirection(f, i, j, size), roughness).x *
                            cubeTexelSolidAngle(i, j, size);
        const double peak = prefilteredGgxBruteForce(cube, axis, roughness).x;
        double width = 0.0; // the angle from the disc's centre where the result falls to half its peak
        while (width < 180.0 && prefilteredGgxBruteForce(cube, at(width), roughness).x > 0.5 * peak) width += 0.5;
        std::printf("disc prefiltered at roughness %.1f: integral / disc's %.5f, centre %.4f, half maximum at %.1f deg\n",
                    roughness, mean / total, peak, width);
        EXPECT_NEAR(mean / total, 1.0, 0.01) << "roughness " << roughness;
        EXPECT_LT(peak, lastPeak);
        EXPECT_GT(width, lastWidth);
        lastPeak = peak;
        lastWidth = width;
    }
}

TEST(IblReference, MirroringTheEnvironmentMirrorsTheResults) {
    const auto radiance = [](glm::dvec3 w) {
        return glm::vec3(float(1.0 + w.x + 0.5 * w.y * w.z), float(std::exp(2.0 * w.x)), float(w.z > 0.3 ? 3.0 : 0.2));
    };
    const auto mirror = [](glm::dvec3 w) { return glm::dvec3(-w.x, w.y, w.z); };
    const CubemapF cube = makeCubemap(16, radiance);
    const CubemapF mirrored = makeCubemap(16, [&](glm::dvec3 w) { return radiance(mirror(w)); });
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.4, 0.5, 0.6)), v = glm::normalize(glm::dvec3(-0.2, 0.3, 0.9));
    const glm::dvec3 f0{0.9, 0.6, 0.3};
    const auto close = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) <= 1e-10 * glm::length(a); };
    EXPECT_TRUE(close(irradianceBruteForce(cube, n), irradianceBruteForce(mirrored, mirror(n))));
    EXPECT_TRUE(close(prefilteredGgxBruteForce(cube, n, 0.6), prefilteredGgxBruteForce(mirrored, mirror(n), 0.6)));
    EXPECT_TRUE(close(specularReflectionBruteForce(cube, n, v, f0, 0.6),
                      specularReflectionBruteForce(mirrored, mirror(n), mirror(v), f0, 0.6)));
    // Schlick: a colourless f0 gives a colourless lobe; f0 = 1 is the upper bound of every f0.
    const glm::dvec3 white = specularReflectionBruteForce(cube, n, v, glm::dvec3(1.0), 0.6);
    const glm::dvec3 tinted = specularReflectionBruteForce(cube, n, v, f0, 0.6);
    for (int c = 0; c < 3; ++c) EXPECT_LE(tinted[c], white[c]);
}

// Not a check: the per-call costs quoted in docs/ibl-reference.md.
TEST(IblReference, PrintCosts) {
    for (uint32_t size : {16u, 32u, 64u}) {
        const CubemapF cube = makeCubemap(size, [](glm::dvec3 w) { return glm::vec3(float(std::max(w.y, 0.0))); });
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.2, 0.9, 0.1)), v = glm::normalize(glm::dvec3(0.1, 0.5, 0.8));
        const auto time = [](int calls, auto&& fn) {
            const auto start = std::chrono::steady_clock::now();
            glm::dvec3 sink{0.0};
            for (int k = 0; k < calls; ++k) sink += fn();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            EXPECT_TRUE(std::isfinite(sink.x));
            return ms / calls;
        };
        const int calls = int(20 * 64 * 64 / (size * size));
        const double sh = time(calls, [&] { return projectSh9(cube)[0]; });
        const double irr = time(calls, [&] { return irradianceBruteForce(cube, n); });
        const double pre = time(calls, [&] { return prefilteredGgxBruteForce(cube, n, 0.5); });
        const double spec = time(calls, [&] { return specularReflectionBruteForce(cube, n, v, glm::dvec3(0.04), 0.5); });
        std::printf("cube %2u: projectSh9 %.3f ms, irradiance %.3f ms, prefiltered %.3f ms, specular %.3f ms per call\n",
                    size, sh, irr, pre, spec);
    }
    const auto start = std::chrono::steady_clock::now();
    const glm::dvec3 albedo = ggxSpecularAlbedo(0.5, glm::dvec3(0.04), 0.5);
    std::printf("ggxSpecularAlbedo %.3f ms per call\n",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    EXPECT_GT(albedo.x, 0.0);
}

} // namespace
} // namespace penumbra
