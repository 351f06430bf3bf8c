// SPDX-License-Identifier: MIT
#include "render/DfgLut.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace penumbra {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radicalInverse(uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return double(bits) * 2.3283064365386963e-10;
}

double smithLambda(double cosTheta, double a2) {
    const double c2 = std::max(cosTheta * cosTheta, 1e-12);
    return 0.5 * (-1.0 + std::sqrt(1.0 + a2 * (1.0 - c2) / c2));
}

} // namespace

// Half vectors from GGX's distribution of normals visible from V (Heitz 2018) over a Hammersley
// set: then f cos / pdf with F = 1 is G2(V, L) / G1(V), smooth and at most 1, which converges
// far faster than sampling D alone (whose weight has an edge where L meets the horizon).
glm::vec2 dfgTerms(float nv, float roughness, int samples) {
    const double r = std::clamp(double(roughness), 0.045, 1.0);
    const double alpha = r * r, a2 = alpha * alpha;
    const double cv = std::clamp(double(nv), 1e-4, 1.0), sv = std::sqrt(std::max(0.0, 1.0 - cv * cv));
    // The view in the hemisphere configuration: stretched by alpha, then normalised.
    const glm::dvec3 vh = glm::normalize(glm::dvec3(alpha * sv, 0.0, cv));
    const glm::dvec3 t1 = vh.x > 1e-12 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 t2 = glm::cross(vh, t1);
    const double g1 = 1.0 / (1.0 + smithLambda(cv, a2));
    samples = std::max(samples, 1);
    glm::dvec2 sum{0.0};
    for (int i = 0; i < samples; ++i) {
        const double u1 = (double(i) + 0.5) / double(samples);
        const double phi = 2.0 * kPi * radicalInverse(uint32_t(i));
        const double rr = std::sqrt(u1);
        const double p1 = rr * std::cos(phi);
        double p2 = rr * std::sin(phi);
        const double s = 0.5 * (1.0 + vh.z);
        p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * p2;
        const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
        const glm::dvec3 h = glm::normalize(glm::dvec3(alpha * nh.x, alpha * nh.y, std::max(0.0, nh.z)));
        const glm::dvec3 v{sv, 0.0, cv};
        const double voh = glm::dot(v, h);
        const double nl = 2.0 * voh * h.z - cv;
        if (!(nl > 0.0) || !(voh > 0.0)) continue;
        const double weight = (1.0 / (1.0 + smithLambda(cv, a2) + smithLambda(nl, a2))) / g1;
        const double m = 1.0 - voh;
        const double fc = m * m * m * m * m;
        sum += glm::dvec2((1.0 - fc) * weight, fc * weight);
    }
    return glm::vec2(sum / double(samples));
}

DfgLut computeDfgLut(int size, int samples) {
    DfgLut lut;
    lut.size = std::max(size, 1);
    lut.texels.resize(size_t(lut.size) * size_t(lut.size));
    const float last = float(std::max(lut.size - 1, 1));
    for (int j = 0; j < lut.size; ++j)
        for (int i = 0; i < lut.size; ++i)
            lut.texels[size_t(j) * size_t(lut.size) + size_t(i)] = dfgTerms(float(i) / last, float(j) / last, samples);
    return lut;
}

} // namespace penumbra
