// SPDX-License-Identifier: MIT
// The path tracer's BRDFs: importance sampling agrees with plain evaluation, and no lobe
// reflects more than it receives.
#include "reference/Brdf.h"

#include "reference/Sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace penumbra {
namespace {

constexpr int kSamples = 200000;

// Directional albedo integral of f cos over the hemisphere, twice: by brdf.sample() weights and
// by uniform hemisphere sampling of eval().
struct Albedo {
    glm::dvec3 sampled{0.0};
    glm::dvec3 uniform{0.0};
};

Albedo directionalAlbedo(const Brdf& brdf, float cosView) {
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    const glm::vec3 wo(std::sqrt(1.0f - cosView * cosView), 0.0f, cosView);
    Albedo a;
    SampleStream rng(42, 0, 0);
    for (int i = 0; i < kSamples; ++i) {
        const glm::vec2 u = rng.next2();
        if (const std::optional<BrdfSample> s = brdf.sample(n, wo, {u.x, u.y, rng.next()})) {
            a.sampled += glm::dvec3(s->weight) / double(kSamples);
            EXPECT_NEAR(s->pdf, brdf.pdf(n, wo, s->wi), 1e-3f * s->pdf);
        }
        const glm::vec2 v = rng.next2();
        const float z = v.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * kPi * v.y;
        const glm::vec3 wi(r * std::cos(phi), r * std::sin(phi), z);
        a.uniform += glm::dvec3(brdf.eval(n, wo, wi)) * (double(z) * 2.0 * M_PI / kSamples);
    }
    return a;
}

// Returns the albedo for each view cosine in {1, 0.7, 0.3}.
std::vector<double> expectConsistent(const ReferenceMaterial& m, const char* name) {
    const Brdf brdf(m);
    std::vector<double> albedo;
    for (float cosView : {1.0f, 0.7f, 0.3f}) {
        const Albedo a = directionalAlbedo(brdf, cosView);
        std::printf("%s, cos view %.1f: albedo %.4f sampled, %.4f uniform\n", name, cosView, a.sampled.g,
                    a.uniform.g);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(a.sampled[c], a.uniform[c], 0.05 * std::max(a.uniform[c], 0.1)) << name << " " << cosView;
        albedo.push_back(a.sampled.g);
    }
    return albedo;
}

// Directional albedo of specular * (s + 8) / (8 pi) * (N.H)^s at normal view, where H makes
// half the angle of L: 8 pi N [2 x^(s+4) / (s+4) - x^(s+2) / (s+2)] for x from 1/sqrt(2) to 1.
double blinnPhongNormalAlbedo(double s) {
    const double norm = (s + 8.0) / (8.0 * M_PI);
    auto antiderivative = [s](double x) { return 2.0 * std::pow(x, s + 4.0) / (s + 4.0) - std::pow(x, s + 2.0) / (s + 2.0); };
    return 8.0 * M_PI * norm * (antiderivative(1.0) - antiderivative(std::sqrt(0.5)));
}

TEST(BrdfTest, LambertReflectsItsAlbedo) {
    ReferenceMaterial m;
    m.albedo = {0.2f, 0.5f, 0.9f};
    m.specular = 0.0f;
    const Albedo a = directionalAlbedo(Brdf(m), 0.6f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.sampled[c], m.albedo[c], 1e-5f);
}

// The (s + 8) / (8 pi) lobe is not exactly normalised: at normal view it reflects up to 7.5%
// more than it receives (1.0625 at s = 4, 1.046 at s = 32; the maximum 1.0752 is at s = 8.8).
TEST(BrdfTest, NormalisedBlinnPhongSamplesConsistentlyAndMatchesItsClosedForm) {
    for (float shininess : {4.0f, 32.0f, 256.0f}) {
        ReferenceMaterial m;
        m.albedo = glm::vec3(0.0f);
        m.specular = 1.0f;
        m.shininess = shininess;
        const std::vector<double> albedo = expectConsistent(m, "Blinn-Phong lobe");
        const double expected = blinnPhongNormalAlbedo(shininess);
        std::printf("shininess %.0f: closed form at normal view %.4f\n", shininess, expected);
        EXPECT_NEAR(albedo[0], expected, 0.01 * expected);
        EXPECT_LE(expected, 1.0753);
        EXPECT_LT(albedo[1], albedo[0]);
        EXPECT_LT(albedo[2], 1.0);
    }
    ReferenceMaterial both;
    both.albedo = glm::vec3(0.5f);
    both.specular = 0.5f;
    both.shininess = 32.0f;
    expectConsistent(both, "Blinn-Phong albedo 0.5 + specular 0.5");
}

TEST(BrdfTest, MetallicRoughnessSamplesConsistentlyAndConservesEnergy) {
    for (float roughness : {0.3f, 0.6f, 1.0f}) {
        ReferenceMaterial metal;
        metal.model = MaterialModel::MetallicRoughness;
        metal.albedo = glm::vec3(1.0f);
        metal.metallic = 1.0f;
        metal.roughness = roughness;
        for (double a : expectConsistent(metal, "white metal")) EXPECT_LE(a, 1.0);
        ReferenceMaterial dielectric = metal;
        dielectric.metallic = 0.0f;
        dielectric.albedo = glm::vec3(0.8f);
        for (double a : expectConsistent(dielectric, "dielectric")) EXPECT_LE(a, 1.0);
    }
}

} // namespace
} // namespace penumbra
