// SPDX-License-Identifier: MIT
// All orders of scattering by Monte Carlo, and the sky images.
//
// Paths start at the camera and walk backwards along the light. Free flights use spectral
// tracking (Kutz et al. 2017, "Spectral and Decomposition Tracking for Rendering Heterogeneous
// Volumes") against the grey majorant mMajorant: tentative collisions at rate mMajorant, each
// one a real scattering or a null collision, chosen with probabilities proportional to the
// throughput-weighted scattering and null coefficients, the throughput of every channel weighted
// by its own coefficients. This is exact (no step size) and carries all three channels on one path.
// Absorption only weights the throughput. At every scattering vertex and ground point the sun is
// added by next-event estimation through transmittance() (a deterministic quadrature). Phase
// sampling: a mixture of the uniform sphere (for Rayleigh) and Henyey-Greenstein with the Mie g
// (for Cornette-Shanks), whose ratios to the true phase functions are bounded.
#include "reference/AtmosphereReference.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

namespace penumbra {
namespace {

constexpr double kPiD = std::numbers::pi;

// SplitMix64 stream seeded by a hash of (seed, stream, sample): reproducible and independent of
// threads and order.
class AtmosphereRng {
public:
    AtmosphereRng(uint64_t seed, uint64_t stream, uint32_t sample)
        : mState(mix(seed ^ mix(stream * 0x9E3779B97F4A7C15ull + mix(sample + 0x632BE59BD9B4E019ull)))) {}

    // Uniform in [0, 1), 53 bits.
    double next() {
        mState += 0x9E3779B97F4A7C15ull;
        return double(mix(mState) >> 11) * 0x1p-53;
    }

private:
    static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    uint64_t mState;
};

// Unit vector whose angle to n has cosine cosTheta, azimuth 2 pi u (Duff et al. 2017 frame).
glm::dvec3 aroundAxis(glm::dvec3 n, double cosTheta, double u) {
    const double s = std::copysign(1.0, n.z), a = -1.0 / (s + n.z), c = n.x * n.y * a;
    const glm::dvec3 t(1.0 + s * n.x * n.x * a, s * c, -s * n.x), b(c, s + n.y * n.y * a, -n.y);
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta)), phi = 2.0 * kPiD * u;
    return glm::normalize(sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * b + cosTheta * n);
}

double sampleHenyeyGreensteinCos(double g, double u) {
    if (std::abs(g) < 1e-4) return 1.0 - 2.0 * u;
    const double k = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
    return std::clamp((1.0 + g * g - k * k) / (2.0 * g), -1.0, 1.0);
}

double maxComponent(glm::dvec3 v) { return std::max({v.x, v.y, v.z}); }

} // namespace

double scatteringDirectionPdf(double cosTheta, double pRayleigh, double g) {
    return pRayleigh / (4.0 * kPiD) + (1.0 - pRayleigh) * henyeyGreensteinPhase(cosTheta, g);
}

ScatteringSample sampleScatteringDirection(glm::dvec3 dir, double pRayleigh, double g, double u0, double u1, double u2) {
    const double cosTheta = u0 < pRayleigh ? 1.0 - 2.0 * u1 : sampleHenyeyGreensteinCos(g, u1);
    ScatteringSample s;
    s.direction = aroundAxis(dir, cosTheta, u2);
    s.pdf = scatteringDirectionPdf(glm::dot(dir, s.direction), pRayleigh, g);
    return s;
}

glm::dvec3 AtmosphereReference::tracePath(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir, uint64_t stream,
                                          uint32_t sample) const {
    AtmosphereRng rng(mOptions.seed, stream, sample);
    const double g = mParams.mieAnisotropy;
    const uint32_t maxOrder = mOptions.maxScatteringOrder;
    glm::dvec3 radiance(0.0), throughput(1.0), o = pos, d = viewDir;
    for (uint32_t order = 1;; ++order) {
        if (maxOrder != 0 && order > maxOrder) break;
        const Segment s = segment(o, d);
        if (!s.inside) break;
        bool scattered = false;
        double t = s.begin;
        Medium m;
        while (mMajorant > 0.0) {
            t -= std::log1p(-rng.next()) / mMajorant;
            if (t >= s.end) break;
            m = mediumAt(glm::length(o + t * d) - mParams.bottomRadius);
            const glm::dvec3 scattering = m.rayleighScattering + m.mieScattering;
            const glm::dvec3 null = glm::max(glm::dvec3(mMajorant) - m.extinction, glm::dvec3(0.0));
            const double ws = glm::dot(throughput, scattering), wn = glm::dot(throughput, null);
            if (!(ws + wn > 0.0)) return radiance; // nothing left to carry
            const double pScatter = ws / (ws + wn);
            if (rng.next() < pScatter) {
                throughput /= mMajorant * pScatter; // times the scattering kernel below
                scattered = true;
                break;
            }
            throughput *= null / (mMajorant * (1.0 - pScatter));
        }
        if (scattered) {
            const glm::dvec3 x = o + t * d;
            const double cosSun = glm::dot(d, sunDir);
            const glm::dvec3 toSun =
                m.rayleighScattering * rayleighPhase(cosSun) + m.mieScattering * cornetteShanksPhase(cosSun, g);
            if (order >= mOptions.minScatteringOrder) radiance += throughput * toSun * transmittance(x, sunDir);
            // Lobe choice by the throughput-weighted share of each kind of scattering.
            const double wr = glm::dot(throughput, m.rayleighScattering);
            const double wm = m.mieScattering * (throughput.x + throughput.y + throughput.z);
            const double pRayleigh = wr + wm > 0.0 ? wr / (wr + wm) : 0.5;
            const double u0 = rng.next(), u1 = rng.next(), u2 = rng.next();
            const ScatteringSample next = sampleScatteringDirection(d, pRayleigh, g, u0, u1, u2);
            const double c = glm::dot(d, next.direction);
            throughput *= (m.rayleighScattering * rayleighPhase(c) + m.mieScattering * cornetteShanksPhase(c, g)) / next.pdf;
            o = x;
            d = next.direction;
        } else if (s.hitsGround) {
            const glm::dvec3 x = o + s.end * d, n = glm::normalize(x);
            const double cosSun = glm::dot(n, sunDir);
            if (cosSun > 0.0 && order >= mOptions.minScatteringOrder)
                radiance += throughput * mParams.groundAlbedo / kPiD * cosSun * transmittance(x, sunDir);
            // Cosine-weighted bounce: BRDF * cos / pdf = albedo.
            const double u = rng.next();
            d = aroundAxis(n, std::sqrt(u), rng.next());
            throughput *= mParams.groundAlbedo;
            o = x;
        } else {
            break; // left the atmosphere: space is black but for the sun, counted by NEE
        }
        if (order >= mOptions.rouletteOrder) {
            const double survive = std::min(1.0, maxComponent(throughput));
            if (!(rng.next() < survive)) break;
            throughput /= survive;
        }
    }
    return radiance;
}

SkyEstimate AtmosphereReference::skyLuminanceEstimate(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir,
                                                      uint64_t stream) const {
    const uint32_t n = mOptions.samples;
    glm::dvec3 sum(0.0), sumSq(0.0);
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 l = tracePath(pos, viewDir, sunDir, stream, i);
        sum += l;
        sumSq += l * l;
    }
    SkyEstimate e;
    e.mean = sum / double(n);
    if (n > 1) {
        const glm::dvec3 variance = glm::max(sumSq - sum * e.mean, glm::dvec3(0.0)) / double(n - 1);
        e.standardError = glm::sqrt(variance / double(n));
    }
    return e;
}

SkyImage AtmosphereReference::renderSky(const SkyCamera& camera, glm::dvec3 sunDir, SkyEstimator estimator) const {
    return render(camera, sunDir, estimator, false);
}

SkyImage AtmosphereReference::renderSkyLatLong(const SkyCamera& camera, glm::dvec3 sunDir,
                                               SkyEstimator estimator) const {
    return render(camera, sunDir, estimator, true);
}

SkyImage AtmosphereReference::render(const SkyCamera& camera, glm::dvec3 sunDir, SkyEstimator estimator,
                                     bool latLong) const {
    SkyImage image;
    image.width = camera.width;
    image.height = camera.height;
    const size_t count = size_t(camera.width) * camera.height;
    image.pixels.assign(count, glm::vec3(0.0f));
    const bool allOrders = estimator == SkyEstimator::AllOrders;
    if (allOrders) image.standardError.assign(count, glm::vec3(0.0f));
    if (count == 0) return image;

    const glm::dvec3 forward = glm::normalize(camera.forward);
    const glm::dvec3 up = latLong ? glm::normalize(camera.position) : glm::normalize(camera.up);
    // Lat-long: north is forward on the horizon (any horizontal direction when forward is vertical).
    glm::dvec3 north = forward - glm::dot(forward, up) * up;
    if (glm::dot(north, north) < 1e-12) north = aroundAxis(up, 0.0, 0.0);
    north = glm::normalize(north);
    const glm::dvec3 right = glm::normalize(glm::cross(latLong ? north : forward, up));
    const glm::dvec3 trueUp = glm::cross(right, forward);
    const double tanHalf = std::tan(glm::radians(camera.verticalFovDeg) * 0.5);
    const double aspect = double(camera.width) / camera.height;

    const auto direction = [&](uint32_t x, uint32_t y) {
        const double u = (x + 0.5) / camera.width, v = (y + 0.5) / camera.height;
        if (latLong) {
            const double azimuth = (2.0 * u - 1.0) * kPiD, elevation = (0.5 - v) * kPiD;
            return glm::normalize(std::cos(elevation) * (std::cos(azimuth) * north + std::sin(azimuth) * right) +
                                  std::sin(elevation) * up);
        }
        return glm::normalize(forward + (2.0 * u - 1.0) * aspect * tanHalf * right + (1.0 - 2.0 * v) * tanHalf * trueUp);
    };

    std::atomic<uint32_t> nextRow{0};
    const auto work = [&] {
        for (uint32_t y = nextRow++; y < camera.height; y = nextRow++)
            for (uint32_t x = 0; x < camera.width; ++x) {
                const size_t index = size_t(y) * camera.width + x;
                const glm::dvec3 dir = direction(x, y);
                if (allOrders) {
                    const SkyEstimate e = skyLuminanceEstimate(camera.position, dir, sunDir, index);
                    image.pixels[index] = glm::vec3(e.mean);
                    image.standardError[index] = glm::vec3(e.standardError);
                } else {
                    image.pixels[index] = glm::vec3(singleScattering(camera.position, dir, sunDir));
                }
            }
    };
    const uint32_t threads = std::min(camera.height, mOptions.threads != 0 ? mOptions.threads
                                                                           : std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (uint32_t i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (std::thread& thread : pool) thread.join();
    return image;
}

} // namespace penumbra
