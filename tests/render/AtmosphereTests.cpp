// SPDX-License-Identifier: MIT
// The physical sky (Hillaire 2020 LUTs on the GPU) against the CPU atmosphere reference
// (src/reference/AtmosphereReference: Simpson single scattering and a Monte Carlo path tracer for
// the higher orders, independent of the shaders), and its stability where atmospheres fail.
#include "bench/SkyComparison.h"
#include "render/AtmosphereModel.h"
#include "support/HeadlessFixture.h"

#include <cmath>

namespace penumbra {
namespace {

constexpr float kPi = 3.14159265f;

class AtmosphereSky : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(64, 48);
        mSettings.sky.model = int(SkyModel::Physical);
        mSettings.shadow.enabled = false;
    }
    // The sky (nothing else in the scene) from `altitude` metres, the camera `pitchDeg` up.
    SceneView render(float sunElevationDeg, float altitude, float pitchDeg, float fovDeg = 90.0f) {
        for (Entity e : mEntities) mScene.destroyEntity(e);
        mEntities.clear();
        const float el = glm::radians(sunElevationDeg);
        mEntities.push_back(addSun({0.0f, std::sin(el), std::cos(el)}, glm::vec3(1.0f), 1.0f));
        const float p = glm::radians(pitchDeg);
        const glm::vec3 eye{0.0f, altitude, 0.0f};
        mEntities.push_back(addCamera(eye, eye + glm::vec3(0.0f, std::sin(p), std::cos(p)), fovDeg));
        return renderOnce(mEntities.back(), mSettings, {.hdr = true});
    }
    RenderSettings mSettings;
    std::vector<Entity> mEntities;
};

TEST_F(AtmosphereSky, MatchesTheCpuReferenceAtNoonAndAtSunset) {
    AtmosphereOptions options;
    options.samples = 1024; // the reference converged: 4096 paths change the errors below by < 0.003
    options.minScatteringOrder = 2; // referenceSky adds single scattering deterministically
    options.threads = 2;
    auto reference = AtmosphereReference::create(atmosphereParams(mSettings.atmosphere), options);
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    // Measured (lavapipe, 2026-12-20): 2.6 % and 0.8 degrees at 40, 5.0 % and 1.5 degrees at 4:
    // Hillaire's isotropic higher orders and 30 steps a texel against the exact transfer.
    struct Bound {
        float elevation;
        double relative, colourDeg;
    };
    for (const Bound& b : {Bound{40.0f, 0.04, 1.5}, Bound{4.0f, 0.08, 2.5}}) {
        const float elevation = b.elevation;
        SCOPED_TRACE("sun elevation " + std::to_string(elevation));
        const SceneView view = render(elevation, 2.0f, 20.0f);
        const auto samples = skySamples(view, mWidth, mHeight, 6);
        const float el = glm::radians(elevation);
        const auto ref = referenceSky(*reference, 2.0, {0.0, std::sin(el), std::cos(el)}, samples);
        const SkyError e = compareSky(mRender->capturedHdr(), samples, ref, kPi);
        std::printf("sun %.0f deg: %zu samples, PSNR %.1f dB, mean relative %.3f, max %.3f, colour %.2f deg\n",
                    elevation, e.count, e.psnrDb, e.meanRelative, e.maxRelative, e.colourDeg);
        ASSERT_GT(e.count, 50u);
        EXPECT_LT(e.meanRelative, b.relative);
        EXPECT_LT(e.colourDeg, b.colourDeg);
    }
}

// The sun's light at the ground is the atmosphere's transmittance: white-ish at noon, red at
// sunset. The engine's CPU march against the reference's own.
TEST(AtmosphereModel, SunTransmittanceMatchesTheReference) {
    const AtmosphereSettings a;
    auto reference = AtmosphereReference::create(atmosphereParams(a));
    ASSERT_TRUE(reference.ok());
    for (float elevation : {90.0f, 40.0f, 10.0f, 2.0f}) {
        const float el = glm::radians(elevation);
        const glm::vec3 toSun{0.0f, std::sin(el), std::cos(el)};
        const glm::vec3 t =
            sunTransmittance(makeAtmosphereUniforms(a, glm::vec3(0.0f, 2.0f, 0.0f), glm::vec3(1.0f), 0.53f), toSun);
        const glm::dvec3 want =
            reference->transmittance(positionAtAltitude(reference->params(), 2.0), glm::dvec3(toSun));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], want[c], 0.01 * want[c] + 1e-4) << elevation << " channel " << c;
    }
    const glm::vec3 sunset = sunTransmittance(makeAtmosphereUniforms(a, glm::vec3(0.0f), glm::vec3(1.0f), 0.53f),
                                              {0.0f, std::sin(glm::radians(2.0f)), std::cos(glm::radians(2.0f))});
    EXPECT_GT(sunset.r, 3.0f * sunset.b) << "a low sun is red";
}

// Where atmospheres break: the sun at the zenith, on the horizon, in civil (-6) and astronomical
// (-18) twilight; the camera on the ground, at 10 km, in space (100 km) and under the ground; half
// and full float LUTs. Every pixel finite and non-negative, night dark, space black above.
TEST_F(AtmosphereSky, StableForExtremeSunsCamerasAndPrecisions) {
    auto maxLuminance = [&] {
        const ImageF& hdr = mRender->capturedHdr();
        float m = 0.0f;
        for (size_t i = 0; i < hdr.rgba.size(); ++i) {
            EXPECT_TRUE(std::isfinite(hdr.rgba[i]) && hdr.rgba[i] >= 0.0f) << "pixel value " << hdr.rgba[i];
            if (i % 4 != 3) m = std::max(m, hdr.rgba[i]);
        }
        return m;
    };
    for (bool fp16 : {true, false}) {
        mSettings.atmosphere.fp16 = fp16;
        for (float altitude : {2.0f, 10000.0f, 100000.0f, -50.0f}) {
            float noon = 0.0f;
            for (float elevation : {90.0f, 0.0f, -6.0f, -18.0f}) {
                SCOPED_TRACE("fp16 " + std::to_string(fp16) + " altitude " + std::to_string(altitude) + " sun " +
                             std::to_string(elevation));
                // From space, down at the planet's limb (the horizon dips 10 degrees at 100 km).
                render(elevation, altitude, altitude > 50000.0f ? -20.0f : 45.0f, 60.0f);
                const float sky = maxLuminance();
                if (elevation == 90.0f) noon = sky;
                if (elevation == 90.0f) {
                    EXPECT_GT(noon, 0.0f);
                }
                // (From space the limb far away is still sunlit then.)
                if (elevation == -18.0f && altitude < 1000.0f) {
                    EXPECT_LT(sky, 1e-3f * noon) << "astronomical twilight is night";
                }
                if (elevation == -6.0f && altitude < 1000.0f) {
                    EXPECT_GT(sky, 1e-4f * noon) << "civil twilight glows";
                }
            }
        }
    }
    // Above the atmosphere the sky overhead is black; from the ground it is blue.
    render(60.0f, 100000.0f, 80.0f, 30.0f);
    const float space = maxLuminance();
    render(60.0f, 2.0f, 80.0f, 30.0f);
    EXPECT_LT(space, 0.05f * maxLuminance());
}

} // namespace
} // namespace penumbra
