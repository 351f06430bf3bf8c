// SPDX-License-Identifier: MIT
// The reference metallic-roughness BRDF: its quadrature against the path tracer's independently
// written lobe, and the white furnace on the material itself: no roughness, metalness or view
// reflects more than it receives, and what the uncompensated lobe loses is printed as the table
// of docs/accuracy.md.
#include "reference/MetallicRoughness.h"

#include "reference/Brdf.h"
#include "reference/Sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace penumbra {
namespace {

ReferenceMaterial white(float metallic, float roughness) {
    return {.albedo = glm::vec3(1.0f), .model = MaterialModel::MetallicRoughness, .metallic = metallic,
            .roughness = roughness};
}

glm::vec3 viewAt(float nv) { return {std::sqrt(1.0f - nv * nv), 0.0f, nv}; }

// The quadrature's albedo of a white metal's lobe (F = 1) against the mean weight of the path
// tracer's importance-sampled lobe (Brdf.cpp: its own D, V, F and sampling code).
TEST(MetallicRoughness, QuadratureMatchesThePathTracersSampledLobe) {
    const glm::vec3 n{0, 0, 1};
    for (float roughness : {0.1f, 0.4f, 0.7f, 1.0f}) {
        const MetallicRoughnessLobe lobe(white(1.0f, roughness), false);
        const Brdf brdf(white(1.0f, roughness));
        for (float nv : {0.2f, 0.5f, 0.9f}) {
            constexpr int kSamples = 100000;
            SampleStream rng(7, 0, 0);
            double sum = 0.0;
            for (int i = 0; i < kSamples; ++i) {
                const glm::vec2 u = rng.next2();
                if (auto s = brdf.sample(n, viewAt(nv), {u.x, u.y, rng.next()})) sum += s->weight.r;
            }
            EXPECT_NEAR(lobe.ambient(n, viewAt(nv)).r, sum / kSamples, 0.01)
                << "roughness " << roughness << " nv " << nv;
        }
    }
}

// ambient() is the albedo of the BRDF direct() evaluates: a direct sum of direct() over a fine
// grid of the hemisphere gives it (for lobes wide enough for a uniform grid).
TEST(MetallicRoughness, AmbientIsTheHemisphereIntegralOfTheDirectTerm) {
    const glm::vec3 n{0, 0, 1};
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.5f, 0.9f}) {
            const MetallicRoughnessLobe lobe({.albedo = {0.9f, 0.5f, 0.2f}, .model = MaterialModel::MetallicRoughness,
                                              .metallic = metallic, .roughness = roughness},
                                             true);
            for (float nv : {0.3f, 0.8f}) {
                constexpr int kSteps = 512;
                glm::dvec3 sum{0.0};
                for (int i = 0; i < kSteps; ++i)
                    for (int j = 0; j < kSteps; ++j) {
                        // Uniform in cos(theta) and phi: dw = d(cos) dphi.
                        const float c = (float(i) + 0.5f) / kSteps, s = std::sqrt(1.0f - c * c);
                        const float phi = 2.0f * kPi * (float(j) + 0.5f) / kSteps;
                        const glm::vec3 l{s * std::cos(phi), s * std::sin(phi), c};
                        sum += glm::dvec3(lobe.direct(n, l, viewAt(nv))) / double(kPi);
                    }
                const glm::dvec3 integral = sum * (2.0 * M_PI / (double(kSteps) * kSteps));
                const glm::vec3 albedo = lobe.ambient(n, viewAt(nv));
                for (int ch = 0; ch < 3; ++ch)
                    EXPECT_NEAR(integral[ch], albedo[ch], 5e-3) << metallic << " " << roughness << " " << nv;
            }
        }
}

// White furnace: the directional albedo (what a uniform white environment returns toward the
// viewer) of a white material never exceeds 1. Prints the single-scattering loss per roughness.
TEST(MetallicRoughness, NoWhiteMaterialReflectsMoreThanItReceives) {
    const glm::vec3 n{0, 0, 1};
    std::printf("roughness | white metal, uncompensated: E at N.V = 1, 0.5, 0.1 | compensated | "
                "white dielectric max\n");
    for (int r = 0; r <= 10; ++r) {
        const float roughness = float(r) / 10.0f;
        double maxDielectric = 0.0, minCompensated = 2.0, maxCompensated = 0.0;
        for (float metallic : {0.0f, 0.5f, 1.0f}) {
            const MetallicRoughnessLobe lobe(white(metallic, roughness), true);
            for (int k = 1; k <= 20; ++k) {
                const float nv = float(k) / 20.0f;
                const double albedo = lobe.ambient(n, viewAt(nv)).r;
                EXPECT_LE(albedo, 1.0 + 2e-3) << "metallic " << metallic << " roughness " << roughness << " nv " << nv;
                if (metallic == 0.0f) maxDielectric = std::max(maxDielectric, albedo);
                if (metallic == 1.0f) {
                    minCompensated = std::min(minCompensated, albedo);
                    maxCompensated = std::max(maxCompensated, albedo);
                }
            }
        }
        // A white metal with compensation reflects everything at every view.
        EXPECT_NEAR(minCompensated, 1.0, 2e-3);
        EXPECT_NEAR(maxCompensated, 1.0, 2e-3);
        const MetallicRoughnessLobe bare(white(1.0f, roughness), false);
        std::printf("%.1f | %.4f %.4f %.4f | %.4f..%.4f | %.4f\n", roughness, bare.ambient(n, viewAt(1.0f)).r,
                    bare.ambient(n, viewAt(0.5f)).r, bare.ambient(n, viewAt(0.1f)).r, minCompensated, maxCompensated,
                    maxDielectric);
    }
    // A mirror loses nothing; the roughest lobe loses most of a half.
    EXPECT_NEAR(MetallicRoughnessLobe(white(1.0f, 0.0f), false).ambient(n, viewAt(1.0f)).r, 1.0, 2e-3);
    EXPECT_LT(MetallicRoughnessLobe(white(1.0f, 1.0f), false).ambient(n, viewAt(1.0f)).r, 0.6);
}

} // namespace
} // namespace penumbra
