// SPDX-License-Identifier: MIT
#pragma once
// A spherical, horizontally uniform Earth-like atmosphere: Rayleigh and Mie scattering with
// exponential density profiles and an ozone absorption layer with a tent profile. Defaults are
// those of Hillaire 2020 ("A Scalable and Production Ready Sky and Atmosphere Rendering
// Technique"), which takes them from Bruneton 2017. Distances in metres, coefficients per metre.
// The three channels are the engine's RGB wavelengths, as in Hillaire's paper (about 680, 550
// and 440 nm); no spectral conversion is implied.
#include <glm/glm.hpp>

#include <cmath>
#include <string>

namespace penumbra {

struct AtmosphereParams {
    double bottomRadius = 6360e3; // m, planet centre to the ground
    double topRadius = 6460e3;    // m, planet centre to the top of the atmosphere (density 0 above)

    // Rayleigh: scattering only; density exp(-altitude / rayleighScaleHeight).
    glm::dvec3 rayleighScattering{5.802e-6, 13.558e-6, 33.1e-6}; // 1/m at the ground
    double rayleighScaleHeight = 8000.0;                          // m

    // Mie (aerosols): grey; absorption = mieExtinction - mieScattering; density
    // exp(-altitude / mieScaleHeight). Phase: Cornette-Shanks with anisotropy mieAnisotropy.
    double mieScattering = 3.996e-6; // 1/m at the ground
    double mieExtinction = 4.440e-6; // 1/m at the ground, >= mieScattering
    double mieScaleHeight = 1200.0;  // m
    double mieAnisotropy = 0.8;      // g, mean cosine of the scattering angle, |g| < 1

    // Ozone: absorption only; density max(0, 1 - |altitude - ozoneCenterAltitude| / ozoneHalfWidth).
    glm::dvec3 ozoneAbsorption{0.650e-6, 1.881e-6, 0.085e-6}; // 1/m at the peak of the tent
    double ozoneCenterAltitude = 25e3;                         // m
    double ozoneHalfWidth = 15e3;                              // m, > 0

    glm::dvec3 groundAlbedo{0.3, 0.3, 0.3}; // Lambertian ground reflectance, each in [0, 1]

    // False (and the first reason in *why, when given) unless every value is finite, 0 <
    // bottomRadius < topRadius, scale heights and ozone half width > 0, every coefficient >= 0,
    // mieExtinction >= mieScattering, |mieAnisotropy| < 1 and the albedo lies in [0, 1].
    bool valid(std::string* why = nullptr) const {
        const auto fail = [why](const char* reason) {
            if (why) *why = reason;
            return false;
        };
        const auto finite3 = [](glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
        const auto nonNegative3 = [](glm::dvec3 v) { return v.x >= 0.0 && v.y >= 0.0 && v.z >= 0.0; };
        const double scalars[] = {bottomRadius,  topRadius,     rayleighScaleHeight, mieScattering,  mieExtinction,
                                  mieScaleHeight, mieAnisotropy, ozoneCenterAltitude, ozoneHalfWidth};
        for (double s : scalars)
            if (!std::isfinite(s)) return fail("atmosphere: a parameter is not finite");
        if (!finite3(rayleighScattering) || !finite3(ozoneAbsorption) || !finite3(groundAlbedo))
            return fail("atmosphere: a parameter is not finite");
        if (!(bottomRadius > 0.0)) return fail("atmosphere: bottomRadius must be > 0");
        if (!(topRadius > bottomRadius)) return fail("atmosphere: topRadius must be > bottomRadius");
        if (!(rayleighScaleHeight > 0.0) || !(mieScaleHeight > 0.0))
            return fail("atmosphere: scale heights must be > 0");
        if (!(ozoneHalfWidth > 0.0)) return fail("atmosphere: ozoneHalfWidth must be > 0");
        if (!nonNegative3(rayleighScattering) || !nonNegative3(ozoneAbsorption) || mieScattering < 0.0)
            return fail("atmosphere: scattering and absorption coefficients must be >= 0");
        if (mieExtinction < mieScattering)
            return fail("atmosphere: mieExtinction must be >= mieScattering (absorption >= 0)");
        if (!(std::abs(mieAnisotropy) < 1.0)) return fail("atmosphere: |mieAnisotropy| must be < 1");
        if (!nonNegative3(groundAlbedo) || groundAlbedo.x > 1.0 || groundAlbedo.y > 1.0 || groundAlbedo.z > 1.0)
            return fail("atmosphere: groundAlbedo must lie in [0, 1]");
        return true;
    }
};

} // namespace penumbra
