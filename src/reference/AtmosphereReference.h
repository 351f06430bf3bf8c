// SPDX-License-Identifier: MIT
#pragma once
// CPU ground truth of sky light in an AtmosphereParams atmosphere, written from the radiative
// transfer equation (docs/atmosphere-reference.md), to score the engine's GPU sky against.
//
// Geometry: positions in metres relative to the planet centre, directions unit vectors. The sun
// is collimated (a point at infinity) in direction sunDir (towards the sun). Everything is
// double precision.
//
// Units: every luminance is per unit sun illuminance, in 1/sr: the radiance arriving at `pos`
// from direction `viewDir` when the sun delivers irradiance 1 on a surface facing it at the top of
// the atmosphere. Times the sun's illuminance in lux there, it is luminance in cd/m^2 (per RGB
// channel, each channel treated as its own band). The sun itself (a delta) is never included;
// its direct light is the sun's illuminance times transmittance(pos, sunDir).
#include "penumbra/core/Result.h"
#include "penumbra/render/AtmosphereParams.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace penumbra {

struct AtmosphereOptions {
    // Simpson steps per smooth piece of a ray (pieces split where the ozone profile has a kink,
    // at the ray's lowest point and at the Earth's shadow); rounded up to even, at least 2.
    uint32_t stepsPerSegment = 64;
    uint32_t samples = 256;          // Monte Carlo paths per skyLuminance estimate
    uint32_t maxScatteringOrder = 0; // medium scatterings + ground bounces per path; 0: unlimited
    // Light scattered fewer times is left out: 2 with singleScattering() added back gives all
    // orders with far less noise where single scattering dominates.
    uint32_t minScatteringOrder = 1;
    uint32_t rouletteOrder = 4;      // Russian roulette from this order on
    uint64_t seed = 0x5EEDull;
    uint32_t threads = 0; // renderSky worker threads; 0: all cores. Images do not depend on it
};

// Mean and standard error of the mean, per channel, of a Monte Carlo estimate.
struct SkyEstimate {
    glm::dvec3 mean{0.0};
    glm::dvec3 standardError{0.0};
};

// Phase functions of the scattering angle's cosine (between the propagation directions before
// and after), each normalised to 1 over the sphere.
double rayleighPhase(double cosTheta);                           // 3/(16 pi) (1 + cos^2)
double cornetteShanksPhase(double cosTheta, double g);           // Hillaire's and Bruneton's Mie phase
double henyeyGreensteinPhase(double cosTheta, double g);         // the proposal used to sample it

// The Monte Carlo estimator's proposal for a new direction after scattering along dir: the
// uniform sphere (for Rayleigh) with probability pRayleigh, else Henyey-Greenstein with g about dir
// (for Cornette-Shanks). u0..u2 uniform in [0, 1); pdf is the mixture's density at the result.
struct ScatteringSample {
    glm::dvec3 direction{0.0};
    double pdf = 0.0;
};
ScatteringSample sampleScatteringDirection(glm::dvec3 dir, double pRayleigh, double g, double u0, double u1, double u2);
double scatteringDirectionPdf(double cosTheta, double pRayleigh, double g);

// The camera `altitude` metres above the ground at the north pole: (0, bottomRadius + altitude, 0).
glm::dvec3 positionAtAltitude(const AtmosphereParams& params, double altitude);
// Unit direction `elevationDeg` above the local horizon at the north pole, `azimuthDeg` from -z
// towards +x (the engine's forward and right with y up).
glm::dvec3 directionFromElevationAzimuth(double elevationDeg, double azimuthDeg);

enum class SkyEstimator { SingleScattering, AllOrders };

struct SkyCamera {
    glm::dvec3 position{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double verticalFovDeg = 60.0;
    uint32_t width = 64;
    uint32_t height = 64;
};

// Row-major, top row first. standardError is empty for SingleScattering.
struct SkyImage {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> pixels;
    std::vector<glm::vec3> standardError;
};

class AtmosphereReference {
public:
    // Fails with the reason when params.valid() fails.
    static Result<AtmosphereReference> create(const AtmosphereParams& params, const AtmosphereOptions& options = {});

    const AtmosphereParams& params() const { return mParams; }
    const AtmosphereOptions& options() const { return mOptions; }

    // Transmittance from pos along dir to the top of the atmosphere; 0 where the ray hits the
    // ground. pos may be outside the atmosphere (then from where the ray enters it).
    glm::dvec3 transmittance(glm::dvec3 pos, glm::dvec3 dir) const;

    // Light scattered exactly once (in the medium, or by the ground) towards pos: a deterministic
    // nested Simpson march, the Earth's shadow included. Ground: Lambertian, albedo/pi.
    glm::dvec3 singleScattering(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir) const;

    // All orders of scattering, ground bounces included: options().samples Monte Carlo paths
    // (spectral delta tracking, next-event estimation to the sun, Russian roulette), unbiased for
    // the exact transfer equation up to the quadrature of sun transmittance. `stream` selects
    // independent random numbers (renderSky passes the pixel index); the same seed, stream and
    // arguments give the same bits.
    SkyEstimate skyLuminanceEstimate(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir, uint64_t stream = 0) const;
    glm::dvec3 skyLuminance(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir, uint64_t stream = 0) const {
        return skyLuminanceEstimate(pos, viewDir, sunDir, stream).mean;
    }

    // Pinhole camera: pixel centres, vertical field of view, square pixels.
    SkyImage renderSky(const SkyCamera& camera, glm::dvec3 sunDir, SkyEstimator estimator) const;
    // Latitude-longitude view around camera.position: columns sweep azimuth -180..180 degrees
    // (0 = camera.forward projected on the horizon, +90 = its right), rows elevation +90 (top) to
    // -90; the local up is normalize(position). fov and up are unused.
    SkyImage renderSkyLatLong(const SkyCamera& camera, glm::dvec3 sunDir, SkyEstimator estimator) const;

    // Extinction and scattering at altitude h (metres above the ground), per metre.
    struct Medium {
        glm::dvec3 extinction{0.0};
        glm::dvec3 rayleighScattering{0.0};
        double mieScattering = 0.0;
    };
    Medium mediumAt(double altitude) const;

private:
    AtmosphereReference(const AtmosphereParams& params, const AtmosphereOptions& options);

    // Where the ray o + t d is inside the atmosphere: [begin, end]; hitsGround when it ends there.
    struct Segment {
        double begin = 0.0, end = 0.0;
        bool inside = false, hitsGround = false;
    };
    Segment segment(glm::dvec3 o, glm::dvec3 d) const;
    // begin, the points in (begin, end) where density or (with shadow) sun visibility is not
    // smooth, and end, sorted: at most 1 + 1 lowest point + 6 ozone kinks + 2 shadow edges + 1.
    struct Splits {
        std::array<double, 11> t{};
        uint32_t count = 0;
    };
    void splitPoints(glm::dvec3 o, glm::dvec3 d, double begin, double end, glm::dvec3 sunDir, bool shadow,
                     Splits& out) const;
    glm::dvec3 opticalDepth(glm::dvec3 o, glm::dvec3 d, double begin, double end) const;
    glm::dvec3 tracePath(glm::dvec3 pos, glm::dvec3 viewDir, glm::dvec3 sunDir, uint64_t stream, uint32_t sample) const;
    SkyImage render(const SkyCamera& camera, glm::dvec3 sunDir, SkyEstimator estimator, bool latLong) const;

    AtmosphereParams mParams;
    AtmosphereOptions mOptions;
    double mMajorant = 0.0; // >= extinction of every channel at every altitude
};

} // namespace penumbra
