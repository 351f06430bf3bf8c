// SPDX-License-Identifier: MIT
// The post pass against each tone mapper's published formula, evaluated on the CPU
// (tests/support/CpuShading.cpp) at the HDR values read back from the same frame.
#include "penumbra/hierarchy/Primitives.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <cmath>
#include <functional>
#include <limits>

namespace penumbra {
namespace {

class ToneMapping : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(8, 8);
        auto quad = mRender->createMesh(makeQuad(8.0f, 8.0f), "quad");
        ASSERT_TRUE(quad.ok());
        mQuad = *quad;
        addSun({0, 1, 0}, glm::vec3(1.0f), 0.0f);
        mCamera = addCamera({0, 0, 1}, {0, 0, 0}, 60.0f);
        mSettings.sky.enabled = false;
        mSettings.sun.ambientIntensity = 0.0f;
    }
    // Renders a screen-filling quad whose HDR radiance is `radiance` (emissive, no lights).
    void show(glm::vec3 radiance, float emissive = 1.0f) {
        if (mObject) mScene.destroyEntity(mObject);
        if (mMaterial) mRender->destroy(mMaterial);
        MaterialDesc d;
        d.baseColor = glm::vec4(radiance, 1.0f);
        d.specularStrength = 0.0f;
        d.emissive = emissive;
        d.cull = CullMode::None;
        mMaterial = *mRender->createMaterial(d);
        mObject = addObject(mQuad, mMaterial, {0, 0, 0});
    }
    void expectDisplayed(const std::function<glm::vec3(glm::vec3)>& reference, const std::string& what) {
        renderOnce(mCamera, mSettings, {.display = true, .hdr = true});
        const glm::vec3 hdr = glm::vec3(mRender->capturedHdr().at(4, 4));
        const uint8_t* px = mRender->capturedDisplay().pixel(4, 4);
        const glm::vec3 mapped = reference(hdr * std::exp2(mSettings.post.exposureEv));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(int(px[c]), int(toUnorm8(linearToSrgb(mapped[c]))), 1)
                << what << " channel " << c << " hdr (" << hdr.r << ", " << hdr.g << ", " << hdr.b << ")";
    }

    RenderSettings mSettings;
    MeshHandle mQuad;
    MaterialHandle mMaterial;
    Entity mCamera, mObject;
};

const glm::vec3 kSamples[] = {{0.02f, 0.02f, 0.02f}, {0.18f, 0.18f, 0.18f}, {1.0f, 0.2f, 0.05f},
                              {4.0f, 1.0f, 0.3f},    {12.0f, 6.0f, 2.0f},   {0.5f, 0.9f, 0.1f}};

TEST_F(ToneMapping, EveryOperatorMatchesItsFormula) {
    const float w = mSettings.post.whitePoint;
    const std::pair<ToneMapper, std::function<glm::vec3(glm::vec3)>> ops[] = {
        {ToneMapper::Aces, [](glm::vec3 x) { return glm::vec3(acesNarkowicz(x.r), acesNarkowicz(x.g), acesNarkowicz(x.b)); }},
        {ToneMapper::Reinhard, [w](glm::vec3 x) { return glm::clamp(reinhardExtended(x, w), 0.0f, 1.0f); }},
        {ToneMapper::Hable, [w](glm::vec3 x) { return hableFilmic(x, w); }},
        {ToneMapper::Neutral, [](glm::vec3 x) { return khronosPbrNeutral(x); }},
        {ToneMapper::None, [](glm::vec3 x) { return glm::clamp(x, 0.0f, 1.0f); }},
    };
    for (glm::vec3 sample : kSamples) {
        show(sample);
        for (const auto& [op, reference] : ops) {
            mSettings.post.toneMapper = int(op);
            expectDisplayed(reference, "operator " + std::to_string(int(op)));
        }
    }
}

TEST_F(ToneMapping, ExposureInEvScalesBeforeTheCurve) {
    show({0.18f, 0.18f, 0.18f});
    for (float ev : {-20.0f, -3.0f, 0.0f, 2.5f, 20.0f}) {
        mSettings.post.exposureEv = ev;
        expectDisplayed([](glm::vec3 x) { return glm::vec3(acesNarkowicz(x.r), acesNarkowicz(x.g), acesNarkowicz(x.b)); },
                        "EV " + std::to_string(ev));
    }
}

TEST_F(ToneMapping, HsvGradingMatchesTheCpuFormula) {
    mSettings.post.toneMapper = int(ToneMapper::None);
    mSettings.post.hueShiftDeg = 120.0f;
    mSettings.post.saturation = 0.5f;
    mSettings.post.value = 0.8f;
    for (glm::vec3 sample : {glm::vec3(0.8f, 0.2f, 0.1f), glm::vec3(0.1f, 0.6f, 0.9f), glm::vec3(0.5f)}) {
        show(sample);
        expectDisplayed([](glm::vec3 x) { return gradeHsv(glm::clamp(x, 0.0f, 1.0f), 120.0f, 0.5f, 0.8f); }, "grading");
    }
}

TEST_F(ToneMapping, NanAndInfDoNotReachTheDisplayAndAreMarkedInTheDebugView) {
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        show(glm::vec3(1.0f, 0.5f, 0.5f), bad); // radiance = colour * emissive
        mSettings.post.nanView = false;
        renderOnce(mCamera, mSettings, {.display = true});
        const uint8_t* px = mRender->capturedDisplay().pixel(4, 4);
        EXPECT_EQ(px[0], 0);
        EXPECT_EQ(px[1], 0);
        EXPECT_EQ(px[2], 0);
        mSettings.post.nanView = true;
        renderOnce(mCamera, mSettings, {.display = true});
        const uint8_t* marked = mRender->capturedDisplay().pixel(4, 4);
        if (std::isnan(bad)) EXPECT_TRUE(marked[0] == 255 && marked[1] == 0 && marked[2] == 255) << "magenta for NaN";
        else EXPECT_TRUE(marked[0] == 0 && marked[1] == 255 && marked[2] == 255) << "cyan for Inf";
    }
}

} // namespace
} // namespace penumbra
