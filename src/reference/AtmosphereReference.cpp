// SPDX-License-Identifier: MIT
// Geometry, media, phase functions, transmittance and deterministic single scattering.
// The Monte Carlo estimator and the images are in AtmosphereMonteCarlo.cpp.
#include "reference/AtmosphereReference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;

// Roots of t^2 + 2 b t + c = 0 (the ray o + t d, |d| = 1, against a sphere: b = o.d,
// c = |o|^2 - r^2), near first; false without real roots. Written to avoid cancellation.
bool sphereRoots(double b, double c, double& nearT, double& farT) {
    const double disc = b * b - c;
    if (disc < 0.0) return false;
    const double q = -b - std::copysign(std::sqrt(disc), b); // |q| = |b| + sqrt(disc)
    if (q == 0.0) {
        nearT = farT = 0.0;
        return true;
    }
    nearT = q;
    farT = c / q;
    if (nearT > farT) std::swap(nearT, farT);
    return true;
}

uint32_t evenSteps(uint32_t steps) { return std::max(2u, steps + (steps & 1u)); }

} // namespace

double rayleighPhase(double cosTheta) { return 3.0 / (16.0 * kPiD) * (1.0 + cosTheta * cosTheta); }

double cornetteShanksPhase(double cosTheta, double g) {
    const double k = 3.0 / (8.0 * kPiD) * (1.0 - g * g) / (2.0 + g * g);
    return k * (1.0 + cosTheta * cosTheta) / std::pow(1.0 + g * g - 2.0 * g * cosTheta, 1.5);
}

double henyeyGreensteinPhase(double cosTheta, double g) {
    return (1.0 - g * g) / (4.0 * kPiD * std::pow(1.0 + g * g - 2.0 * g * cosTheta, 1.5));
}

glm::dvec3 positionAtAltitude(const AtmosphereParams& params, double altitude) {
    return {0.0, params.bottomRadius + altitude, 0.0};
}

glm::dvec3 directionFromElevationAzimuth(double elevationDeg, double azimuthDeg) {
    const double e = glm::radians(elevationDeg), a = glm::radians(azimuthDeg);
    return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

Result<AtmosphereReference> AtmosphereReference::create(const AtmosphereParams& params,
                                                        const AtmosphereOptions& options) {
    std::string why;
    if (!params.valid(&why)) return Error{why};
    return AtmosphereReference(params, options);
}

AtmosphereReference::AtmosphereReference(const AtmosphereParams& params, const AtmosphereOptions& options)
    : mParams(params), mOptions(options) {
    mOptions.stepsPerSegment = evenSteps(options.stepsPerSegment);
    mOptions.samples = std::max(1u, options.samples);
    // Every density is at most 1 above the ground, so the ground-level sum bounds extinction.
    const glm::dvec3 bound = params.rayleighScattering + params.mieExtinction + params.ozoneAbsorption;
    mMajorant = std::max({bound.x, bound.y, bound.z});
}

AtmosphereReference::Medium AtmosphereReference::mediumAt(double altitude) const {
    Medium m;
    if (altitude > mParams.topRadius - mParams.bottomRadius) return m;
    const double h = std::max(altitude, 0.0);
    const double rayleigh = std::exp(-h / mParams.rayleighScaleHeight);
    const double mie = std::exp(-h / mParams.mieScaleHeight);
    const double ozone =
        std::max(0.0, 1.0 - std::abs(h - mParams.ozoneCenterAltitude) / mParams.ozoneHalfWidth);
    m.rayleighScattering = rayleigh * mParams.rayleighScattering;
    m.mieScattering = mie * mParams.mieScattering;
    m.extinction = m.rayleighScattering + mie * mParams.mieExtinction + ozone * mParams.ozoneAbsorption;
    return m;
}

AtmosphereReference::Segment AtmosphereReference::segment(glm::dvec3 o, glm::dvec3 d) const {
    Segment s;
    const double r = glm::length(o), b = glm::dot(o, d);
    double nearT = 0.0, farT = 0.0;
    if (!sphereRoots(b, (r - mParams.topRadius) * (r + mParams.topRadius), nearT, farT) || farT <= 0.0) return s;
    s.inside = true;
    s.begin = std::max(0.0, nearT);
    s.end = farT;
    // Only a ray heading towards the centre can meet the ground, which keeps a ray leaving the
    // ground from meeting it again at t ~ 0 through rounding.
    if (b < 0.0 && sphereRoots(b, (r - mParams.bottomRadius) * (r + mParams.bottomRadius), nearT, farT) &&
        nearT < s.end) {
        s.end = std::max(nearT, s.begin);
        s.hitsGround = true;
    }
    return s;
}

void AtmosphereReference::splitPoints(glm::dvec3 o, glm::dvec3 d, double begin, double end, glm::dvec3 sunDir,
                                      bool shadow, Splits& out) const {
    out.count = 0;
    out.t[out.count++] = begin;
    const auto add = [&](double t) {
        if (t > begin && t < end) out.t[out.count++] = t;
    };
    const double r = glm::length(o), b = glm::dot(o, d);
    add(-b); // lowest point of the ray: the density peaks there
    const double ozone[] = {mParams.ozoneCenterAltitude - mParams.ozoneHalfWidth, mParams.ozoneCenterAltitude,
                            mParams.ozoneCenterAltitude + mParams.ozoneHalfWidth};
    for (double h : ozone) {
        const double shell = mParams.bottomRadius + h;
        double t0 = 0.0, t1 = 0.0;
        if (shell > mParams.bottomRadius && sphereRoots(b, (r - shell) * (r + shell), t0, t1)) {
            add(t0);
            add(t1);
        }
    }
    if (shadow) {
        // The Earth's shadow: the half cylinder of radius bottomRadius behind the planet.
        const glm::dvec3 oPerp = o - glm::dot(o, sunDir) * sunDir, dPerp = d - glm::dot(d, sunDir) * sunDir;
        const double a = glm::dot(dPerp, dPerp);
        if (a > 1e-300) {
            const double bb = glm::dot(oPerp, dPerp) / a, c = (glm::dot(oPerp, oPerp) - mParams.bottomRadius * mParams.bottomRadius) / a;
            double t0 = 0.0, t1 = 0.0;
            if (sphereRoots(bb, c, t0, t1))
                for (double t : {t0, t1})
                    if (glm::dot(o + t * d, sunDir) < 0.0) add(t);
        }
    }
    std::sort(out.t.begin(), out.t.begin() + out.count);
    out.t[out.count++] = end;
}

glm::dvec3 AtmosphereReference::opticalDepth(glm::dvec3 o, glm::dvec3 d, double begin, double end) const {
    Splits splits;
    splitPoints(o, d, begin, end, d, false, splits);
    const uint32_t n = mOptions.stepsPerSegment;
    glm::dvec3 tau(0.0);
    for (uint32_t p = 0; p + 1 < splits.count; ++p) {
        const double a = splits.t[p], h = (splits.t[p + 1] - a) / n;
        glm::dvec3 sum(0.0);
        for (uint32_t j = 0; j <= n; ++j) {
            const double w = (j == 0 || j == n) ? 1.0 : (j & 1u) ? 4.0 : 2.0;
            sum += w * mediumAt(glm::length(o + (a + j * h) * d) - mParams.bottomRadius).extinction;
        }
        tau += sum * (h / 3.0);
    }
    return tau;
}

glm::dvec3 AtmosphereReference::transmittance(glm::dvec3 pos, glm::dvec3 dir) const {
    const Segment s = segment(pos, dir);
    if (!s.inside) return glm::dvec3(1.0);
    if (s.hitsGround) return glm::dvec3(0.0);
    return glm::exp(-opticalDepth(pos, dir, s.begin, s.end));
}

glm::dvec3 AtmosphereReference::singleScattering(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir) const {
    const Segment s = segment(pos, viewDir);
    if (!s.inside) return glm::dvec3(0.0);
    Splits splits;
    splitPoints(pos, viewDir, s.begin, s.end, sunDir, true, splits);
    const double cosTheta = glm::dot(viewDir, sunDir);
    const double phaseR = rayleighPhase(cosTheta), phaseM = cornetteShanksPhase(cosTheta, mParams.mieAnisotropy);
    const uint32_t n = mOptions.stepsPerSegment;
    const auto extinctionAt = [&](double t) {
        return mediumAt(glm::length(pos + t * viewDir) - mParams.bottomRadius).extinction;
    };
    glm::dvec3 tau(0.0), radiance(0.0);
    for (uint32_t p = 0; p + 1 < splits.count; ++p) {
        const double a = splits.t[p], b = splits.t[p + 1], h = (b - a) / n;
        // Sun visibility jumps at the shadow's edge, a split point: the end nodes are evaluated a
        // hair inside the piece so that each side sees its own limit.
        const double nudge = std::min(1e-3, 0.25 * h);
        glm::dvec3 previous = extinctionAt(a), sum(0.0);
        for (uint32_t j = 0; j <= n; ++j) {
            const double t = a + j * h;
            if (j > 0) {
                // Optical depth to each node by Simpson over its sub-interval (midpoint added).
                const glm::dvec3 current = extinctionAt(t);
                tau += (h / 6.0) * (previous + 4.0 * extinctionAt(t - 0.5 * h) + current);
                previous = current;
            }
            const double tEval = j == 0 ? t + nudge : j == n ? t - nudge : t;
            const glm::dvec3 x = pos + tEval * viewDir;
            const Medium m = mediumAt(glm::length(x) - mParams.bottomRadius);
            const glm::dvec3 scattered = m.rayleighScattering * phaseR + m.mieScattering * phaseM;
            const double w = (j == 0 || j == n) ? 1.0 : (j & 1u) ? 4.0 : 2.0;
            sum += w * glm::exp(-tau) * scattered * transmittance(x, sunDir);
        }
        radiance += sum * (h / 3.0);
    }
    if (s.hitsGround) {
        const glm::dvec3 ground = pos + s.end * viewDir;
        const double cosSun = glm::dot(glm::normalize(ground), sunDir);
        if (cosSun > 0.0)
            radiance += glm::exp(-tau) * mParams.groundAlbedo / kPiD * cosSun * transmittance(ground, sunDir);
    }
    return radiance;
}

} // namespace penumbra
