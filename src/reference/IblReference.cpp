// SPDX-License-Identifier: MIT
#include "reference/IblReference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;
constexpr double kMinNv = 1e-4;
constexpr int kAlbedoThetaSteps = 512;
constexpr int kAlbedoPhiSteps = 64; // over half the circle

// Texel centres and solid angles of one cube size, reused by the calls of one thread: the sums
// below are cheap next to the atan2 and normalisations that build them.
struct TexelTable {
    uint32_t size = 0;
    std::vector<glm::dvec3> directions; // 6 * size^2, face-major like CubemapF
    std::vector<double> solidAngles;    // size^2, the same on every face
};

const TexelTable& texelTable(uint32_t size) {
    thread_local TexelTable table;
    if (table.size != size) {
        const size_t n = size_t(size) * size;
        table.directions.resize(6 * n);
        table.solidAngles.resize(n);
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i) {
                table.solidAngles[j * size + i] = cubeTexelSolidAngle(i, j, size);
                for (uint32_t f = 0; f < 6; ++f) table.directions[f * n + j * size + i] = cubeTexelDirection(f, i, j, size);
            }
        table.size = size;
    }
    return table;
}

// fn(direction, solidAngle, radiance) for every texel of the cube.
template <class Fn> void forEachTexel(const CubemapF& cube, Fn&& fn) {
    const TexelTable& table = texelTable(cube.size);
    const size_t n = size_t(cube.size) * cube.size;
    for (uint32_t f = 0; f < 6; ++f) {
        const std::vector<glm::vec3>& face = cube.faces[f];
        const glm::dvec3* directions = table.directions.data() + f * n;
        for (size_t k = 0; k < n; ++k) fn(directions[k], table.solidAngles[k], glm::dvec3(face[k]));
    }
}

// The integral of the solid angle over [0, x] x [0, y] of the face plane at distance 1.
double areaElement(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

double ggxD(double nh2, double a2) {
    const double d = nh2 * (a2 - 1.0) + 1.0;
    return a2 / (kPiD * d * d);
}

double smithV(double nl, double nv, double a2) {
    const double gv = nl * std::sqrt(nv * nv * (1.0 - a2) + a2);
    const double gl = nv * std::sqrt(nl * nl * (1.0 - a2) + a2);
    return 0.5 / (gv + gl);
}

glm::dvec3 schlick(glm::dvec3 f0, double vh) {
    const double m = 1.0 - std::clamp(vh, 0.0, 1.0);
    const double m2 = m * m;
    return f0 + (glm::dvec3(1.0) - f0) * (m2 * m2 * m);
}

double alphaOf(double roughness) {
    const double r = std::clamp(roughness, kIblMinRoughness, 1.0);
    return r * r;
}

bool lobeUnresolved(double alpha, uint32_t size, double minAlphaTexels) { return alpha * double(size) < minAlphaTexels; }

} // namespace

CubemapF makeCubemap(uint32_t size, const std::function<glm::vec3(glm::dvec3 direction)>& radiance) {
    CubemapF cube;
    cube.size = size;
    for (uint32_t f = 0; f < 6; ++f) {
        cube.faces[f].resize(size_t(size) * size);
        for (uint32_t j = 0; j < size; ++j)
            for (uint32_t i = 0; i < size; ++i) cube.faces[f][j * size + i] = radiance(cubeTexelDirection(f, i, j, size));
    }
    return cube;
}

// Inverts the face-selection table of the header at ma = 1.
glm::dvec3 cubeTexelDirection(uint32_t face, uint32_t i, uint32_t j, uint32_t size) {
    const double s = 2.0 * (double(i) + 0.5) / double(size) - 1.0;
    const double t = 2.0 * (double(j) + 0.5) / double(size) - 1.0;
    glm::dvec3 d{0.0};
    switch (face) {
    case 0: d = {1.0, -t, -s}; break;
    case 1: d = {-1.0, -t, s}; break;
    case 2: d = {s, 1.0, t}; break;
    case 3: d = {s, -1.0, -t}; break;
    case 4: d = {s, -t, 1.0}; break;
    default: d = {-s, -t, -1.0}; break;
    }
    return glm::normalize(d);
}

double cubeTexelSolidAngle(uint32_t i, uint32_t j, uint32_t size) {
    const double step = 2.0 / double(size);
    const double x0 = double(i) * step - 1.0, x1 = double(i + 1) * step - 1.0;
    const double y0 = double(j) * step - 1.0, y1 = double(j + 1) * step - 1.0;
    return areaElement(x1, y1) - areaElement(x0, y1) - areaElement(x1, y0) + areaElement(x0, y0);
}

glm::dvec3 sampleCubeNearest(const CubemapF& cube, glm::dvec3 dir) {
    const glm::dvec3 a = glm::abs(dir);
    uint32_t face = 0;
    double sc = 0.0, tc = 0.0, ma = 1.0;
    if (a.x >= a.y && a.x >= a.z) {
        face = dir.x >= 0.0 ? 0 : 1;
        sc = dir.x >= 0.0 ? -dir.z : dir.z;
        tc = -dir.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = dir.y >= 0.0 ? 2 : 3;
        sc = dir.x;
        tc = dir.y >= 0.0 ? dir.z : -dir.z;
        ma = a.y;
    } else {
        face = dir.z >= 0.0 ? 4 : 5;
        sc = dir.z >= 0.0 ? dir.x : -dir.x;
        tc = -dir.y;
        ma = a.z;
    }
    const double size = double(cube.size);
    const auto texel = [&](double c) {
        const double st = 0.5 * (c / ma + 1.0);
        return uint32_t(std::clamp(std::floor(st * size), 0.0, size - 1.0));
    };
    return glm::dvec3(cube.faces[face][texel(tc) * cube.size + texel(sc)]);
}

std::array<double, 9> sh9Basis(glm::dvec3 d) {
    const double c0 = 0.5 * std::sqrt(1.0 / kPiD);       // 0.282095
    const double c1 = std::sqrt(3.0 / (4.0 * kPiD));     // 0.488603
    const double c2 = 0.5 * std::sqrt(15.0 / kPiD);      // 1.092548
    const double c20 = 0.25 * std::sqrt(5.0 / kPiD);     // 0.315392
    const double c22 = 0.25 * std::sqrt(15.0 / kPiD);    // 0.546274
    return {c0,
            c1 * d.y,
            c1 * d.z,
            c1 * d.x,
            c2 * d.x * d.y,
            c2 * d.y * d.z,
            c20 * (3.0 * d.z * d.z - 1.0),
            c2 * d.x * d.z,
            c22 * (d.x * d.x - d.y * d.y)};
}

std::array<glm::dvec3, 9> projectSh9(const CubemapF& cube) {
    std::array<glm::dvec3, 9> sh{};
    sh.fill(glm::dvec3(0.0));
    forEachTexel(cube, [&](glm::dvec3 l, double dw, glm::dvec3 radiance) {
        const std::array<double, 9> y = sh9Basis(l);
        for (size_t k = 0; k < 9; ++k) sh[k] += radiance * (y[k] * dw);
    });
    return sh;
}

glm::dvec3 sh9Irradiance(const std::array<glm::dvec3, 9>& sh, glm::dvec3 n) {
    constexpr std::array<double, 9> kA{kPiD,           2.0 * kPiD / 3.0, 2.0 * kPiD / 3.0, 2.0 * kPiD / 3.0, kPiD / 4.0,
                                       kPiD / 4.0,     kPiD / 4.0,       kPiD / 4.0,       kPiD / 4.0};
    const std::array<double, 9> y = sh9Basis(n);
    glm::dvec3 e{0.0};
    for (size_t k = 0; k < 9; ++k) e += sh[k] * (kA[k] * y[k]);
    return e;
}

glm::dvec3 irradianceBruteForce(const CubemapF& cube, glm::dvec3 n) {
    glm::dvec3 e{0.0};
    forEachTexel(cube, [&](glm::dvec3 l, double dw, glm::dvec3 radiance) {
        const double nl = glm::dot(n, l);
        if (nl > 0.0) e += radiance * (nl * dw);
    });
    return e;
}

// With n = v = r, n.h = cos(angle(r, l) / 2), so (n.h)^2 = (1 + r.l) / 2 without forming h.
glm::dvec3 prefilteredGgxBruteForce(const CubemapF& cube, glm::dvec3 r, double roughness) {
    const double alpha = alphaOf(roughness);
    if (lobeUnresolved(alpha, cube.size, kIblPrefilterMinAlphaTexels)) return sampleCubeNearest(cube, r);
    const double a2 = alpha * alpha;
    glm::dvec3 sum{0.0};
    double weight = 0.0;
    forEachTexel(cube, [&](glm::dvec3 l, double dw, glm::dvec3 radiance) {
        const double rl = glm::dot(r, l);
        if (!(rl > 0.0)) return;
        const double w = ggxD(0.5 * (1.0 + rl), a2) * rl * dw;
        sum += radiance * w;
        weight += w;
    });
    return weight > 0.0 ? sum / weight : glm::dvec3(0.0);
}

glm::dvec3 specularReflectionBruteForce(const CubemapF& cube, glm::dvec3 n, glm::dvec3 v, glm::dvec3 f0,
                                        double roughness) {
    const double alpha = alphaOf(roughness);
    const double nv = std::max(glm::dot(n, v), kMinNv);
    if (lobeUnresolved(alpha, cube.size, kIblSpecularMinAlphaTexels))
        return sampleCubeNearest(cube, glm::reflect(-v, n)) * ggxSpecularAlbedo(nv, f0, roughness);
    const double a2 = alpha * alpha;
    glm::dvec3 sum{0.0};
    forEachTexel(cube, [&](glm::dvec3 l, double dw, glm::dvec3 radiance) {
        const double nl = glm::dot(n, l);
        if (!(nl > 0.0)) return;
        const glm::dvec3 hv = v + l;
        const double len2 = glm::dot(hv, hv);
        if (!(len2 > 1e-24)) return;
        const glm::dvec3 h = hv / std::sqrt(len2);
        const double nh = glm::dot(n, h);
        const glm::dvec3 f = schlick(f0, glm::dot(v, h));
        sum += radiance * f * (ggxD(nh * nh, a2) * smithV(nl, nv, a2) * nl * dw);
    });
    return sum;
}

// Half vectors through u uniform: with t = 1 - u^2 and (n.h)^2 = (1 - t) / (1 + (a^2 - 1) t),
// D (n.h) dw_h = dt dphi / (2 pi) = 2u du dphi / (2 pi) (t alone leaves a 1 / sqrt(1 - t) tail the
// midpoint rule resolves badly at grazing views), and dw_l = 4 (v.h) dw_h, so f (n.l) dw_l =
// V F (n.l) 4 (v.h) / (n.h) 2u du dphi / (2 pi). phi covers half the circle: the lobe is
// symmetric about the plane of n and v.
glm::dvec3 ggxSpecularAlbedo(double nv, glm::dvec3 f0, double roughness) {
    const double alpha = alphaOf(roughness);
    const double a2 = alpha * alpha;
    const double cv = std::clamp(nv, kMinNv, 1.0), sv = std::sqrt(std::max(0.0, 1.0 - cv * cv));
    glm::dvec3 sum{0.0};
    for (int i = 0; i < kAlbedoThetaSteps; ++i) {
        const double u = (double(i) + 0.5) / double(kAlbedoThetaSteps);
        const double t = 1.0 - u * u;
        const double cosH = std::sqrt((1.0 - t) / (1.0 + (a2 - 1.0) * t));
        const double sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
        for (int k = 0; k < kAlbedoPhiSteps; ++k) {
            const double phi = kPiD * (double(k) + 0.5) / double(kAlbedoPhiSteps);
            const double vh = sv * sinH * std::cos(phi) + cv * cosH;
            const double nl = 2.0 * vh * cosH - cv;
            if (!(nl > 0.0) || !(vh > 0.0)) continue;
            sum += schlick(f0, vh) * (2.0 * u * smithV(nl, cv, a2) * nl * 4.0 * vh / cosH);
        }
    }
    return sum / (double(kAlbedoThetaSteps) * kAlbedoPhiSteps);
}

glm::dvec3 octahedralTexelDirection(uint32_t x, uint32_t y, uint32_t size) {
    const glm::dvec2 e = (glm::dvec2(x, y) + 0.5) / double(std::max(size, 1u)) * 2.0 - 1.0;
    glm::dvec3 n{e.x, e.y, 1.0 - std::abs(e.x) - std::abs(e.y)};
    if (n.z < 0.0)
        n = {(1.0 - std::abs(n.y)) * (n.x >= 0.0 ? 1.0 : -1.0), (1.0 - std::abs(n.x)) * (n.y >= 0.0 ? 1.0 : -1.0), n.z};
    return glm::normalize(n);
}

} // namespace penumbra
