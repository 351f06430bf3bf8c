// SPDX-License-Identifier: MIT
// The physical camera's EV100 and exposure against the published definitions (Lagarde and de
// Rousiers 2014 §5.1: EV100 = log2(N^2 / t * 100 / S), H = 1 / (1.2 * 2^EV100)), written out
// here from the photographic tables rather than through the header's formulas.
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/render/PhysicalCamera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace penumbra {
namespace {

TEST(PhysicalCamera, Ev100FollowsTheExposureTable) {
    EXPECT_NEAR(ev100(1.0f, 1.0f, 100.0f), 0.0f, 1e-6f);             // f/1, 1 s, ISO 100 is EV 0
    EXPECT_NEAR(ev100(16.0f, 1.0f / 125.0f, 100.0f), 14.9658f, 1e-3f); // sunny 16: log2(256 * 125)
    EXPECT_NEAR(ev100(1.4f, 1.0f / 60.0f, 800.0f), 3.8783f, 1e-3f);   // indoors at night
    // One stop each: a stop of aperture (sqrt 2), half the time, half the ISO.
    const float base = ev100(8.0f, 1.0f / 250.0f, 200.0f);
    EXPECT_NEAR(ev100(8.0f * std::sqrt(2.0f), 1.0f / 250.0f, 200.0f) - base, 1.0f, 1e-4f);
    EXPECT_NEAR(ev100(8.0f, 1.0f / 500.0f, 200.0f) - base, 1.0f, 1e-4f);
    EXPECT_NEAR(ev100(8.0f, 1.0f / 250.0f, 100.0f) - base, 1.0f, 1e-4f);
}

TEST(PhysicalCamera, ExposureAndUnits) {
    EXPECT_NEAR(exposureFromEv100(0.0f), 1.0f / 1.2f, 1e-6f);
    EXPECT_NEAR(exposureFromEv100(10.0f), 1.0f / (1.2f * 1024.0f), 1e-9f);
    // A reflected-light meter (K = 12.5) at ISO 100: 1 cd/m^2 reads EV100 3, 1000 cd/m^2 about 13.
    EXPECT_NEAR(ev100FromLuminance(1.0f), 3.0f, 1e-6f);
    EXPECT_NEAR(ev100FromLuminance(1000.0f), 12.9658f, 1e-3f);
    // The default sun (1.6) is a clear noon's ~100 000 lx.
    EXPECT_NEAR(illuminanceLux(1.6f), 100531.0f, 1.0f);
    EXPECT_NEAR(intensityFromLux(illuminanceLux(2.2f)), 2.2f, 1e-6f);
}

TEST(PhysicalCamera, ModesGiveTheirMultiplier) {
    RenderSettings s;
    s.post.exposureEv = 1.5f;
    EXPECT_EQ(exposureMode(s), ExposureMode::Manual); // today's images by default
    EXPECT_NEAR(exposureScale(s), std::exp2(1.5f), 1e-6f);
    s.camera.mode = int(ExposureMode::Physical);
    s.camera.aperture = 4.0f;
    s.camera.shutterTime = 1.0f / 100.0f;
    s.camera.iso = 200.0f;
    const float ev = std::log2(16.0f * 100.0f * 0.5f); // N^2 / t * 100 / S
    EXPECT_NEAR(exposureScale(s), kNitsPerUnit / (1.2f * std::exp2(ev)) * std::exp2(1.5f), 1e-4f);
    s.camera.mode = int(ExposureMode::Manual);
    s.exposure.enabled = true;
    EXPECT_EQ(exposureMode(s), ExposureMode::Auto);
}

TEST(PhysicalCamera, ScaledParameterSpeaksItsOwnUnit) {
    float intensity = 1.0f;
    ParameterRegistry r;
    r.addFloat("sun.intensity", &intensity, 0.0f, 100.0f);
    r.addScaledFloat("sun.illuminance", &intensity, illuminanceLux(1.0f), 0.0f, illuminanceLux(100.0f));
    ASSERT_TRUE(r.set("sun.illuminance", "100000").ok());
    EXPECT_NEAR(intensity, 100000.0f / (kPi * kNitsPerUnit), 1e-5f);
    ASSERT_TRUE(r.set("sun.intensity", "2").ok());
    EXPECT_NEAR(std::stof(*r.get("sun.illuminance")), illuminanceLux(2.0f), 1.0f);
    EXPECT_FALSE(r.set("sun.illuminance", "1e9").ok()); // beyond 100 in sun.intensity's units
    EXPECT_NEAR(intensity, 2.0f, 1e-6f);
}

} // namespace
} // namespace penumbra
