// SPDX-License-Identifier: MIT
// PCSS against the disc sun, through the penumbra experiment on lavapipe: three slab edges
// 0.08, 1 and 2.5 m above the ground, their 10%-90% shadow widths measured on the GPU's shadow
// factor and on the path tracer's share of the sun's disc (PathTracer::sunVisibility).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace penumbra {
namespace {

class PenumbraExperimentTest : public ::testing::Test {
protected:
    void SetUp() override {
        mLog.setEchoLevel(LogLevel::Warning);
        auto render = RenderContext::create({.width = 160, .height = 90, .validation = true}, mLog);
        ASSERT_TRUE(render.ok()) << render.error().message;
        mRender = std::move(*render);
        for (auto& e : mExperiments = makeExperiments())
            if (e->name() == "penumbra") mExperiment = e.get();
        ASSERT_NE(mExperiment, nullptr);
        BenchOptions options;
        options.quick = true;
        options.warmupFrames = 1;
        options.measuredFrames = 1;
        mContext = std::make_unique<BenchContext>(mLog, *mRender, options);
        const Status setUp = mExperiment->setUp(*mContext);
        ASSERT_TRUE(setUp.ok()) << setUp.error().message;
    }
    void TearDown() override {
        if (!mRender) return;
        if (mExperiment && mContext) mExperiment->tearDown(*mContext);
        mRender->waitIdle();
        EXPECT_EQ(mRender->validationMessageCount(), 0u) << "validation messages were reported (see the log above)";
    }
    BenchRow run(const char* filter, const char* diameter) {
        BenchRow row;
        row.settings = {{"sun.angularDiameter", diameter}, {"shadow.filter", filter}};
        const Status applied = mContext->applyCase(row.settings);
        EXPECT_TRUE(applied.ok()) << applied.error().message;
        const Status ran = mExperiment->run(*mContext, row);
        EXPECT_TRUE(ran.ok()) << ran.error().message;
        std::printf("%s %s deg: width contact %.4f mid %.4f far %.4f m (path traced %.4f %.4f %.4f, geometry %.4f %.4f "
                    "%.4f), profile RMSE %.4f\n",
                    filter, diameter, row.metric("width_contact_m"), row.metric("width_mid_m"), row.metric("width_far_m"),
                    row.metric("ref_width_contact_m"), row.metric("ref_width_mid_m"), row.metric("ref_width_far_m"),
                    row.metric("geo_width_contact_m"), row.metric("geo_width_mid_m"), row.metric("geo_width_far_m"),
                    row.metric("profile_rmse"));
        return row;
    }

    Log mLog;
    std::unique_ptr<RenderContext> mRender;
    std::vector<std::unique_ptr<Experiment>> mExperiments;
    Experiment* mExperiment = nullptr;
    std::unique_ptr<BenchContext> mContext;
};

// Under a 2-degree sun the geometry gives the far edge (2.5 m up) a penumbra 2.5 times as wide
// as the middle one's (1 m). The path tracer must agree with the geometry (8 %: its profile is
// 400 pixels of 1024 disc rays), and PCSS with the path tracer within 15 % for each width and for
// their ratio: what is left is the filter's bilinear footprint (about one texel, 1 cm on the
// ground, against 4.8 and 12 cm) and the 16-tap disc's sampling noise over 90 rows of 160 pixels.
TEST_F(PenumbraExperimentTest, PcssPenumbraWidensWithCasterDistanceAsGeometrySays) {
    const BenchRow row = run("pcss", "2");
    for (const char* edge : {"mid", "far"}) {
        const std::string n = edge;
        const double geo = row.metric("geo_width_" + n + "_m"), ref = row.metric("ref_width_" + n + "_m");
        EXPECT_NEAR(ref, geo, 0.08 * geo) << edge;
        EXPECT_NEAR(row.metric("width_" + n + "_m"), ref, 0.15 * ref) << edge;
    }
    EXPECT_NEAR(row.metric("geo_width_far_m") / row.metric("geo_width_mid_m"), 2.5, 0.05);
    EXPECT_NEAR(row.metric("far_over_mid"), row.metric("ref_far_over_mid"), 0.15 * row.metric("ref_far_over_mid"));
    // A fixed kernel does not widen: PCF 3x3's far and middle widths are the same texel footprint.
    const BenchRow pcf = run("pcf3x3", "2");
    EXPECT_LT(pcf.metric("far_over_mid"), 1.3);
}

// The contact edge (8 cm up) has a 4 mm penumbra, under one texel of the 2048 map (about 8 mm):
// PCSS falls back to its least kernel (radius 1 texel), as sharp as PCF 3x3 and far sharper
// than the far edge's and than PCF 7x7's.
TEST_F(PenumbraExperimentTest, ContactShadowStaysSharp) {
    const BenchRow pcss = run("pcss", "2"), pcf3 = run("pcf3x3", "2"), pcf7 = run("pcf7x7", "2");
    const double contact = pcss.metric("width_contact_m");
    EXPECT_GT(contact, 0.0);
    EXPECT_LT(contact, 1.3 * pcf3.metric("width_contact_m"));
    EXPECT_LT(contact, 0.5 * pcf7.metric("width_contact_m"));
    EXPECT_LT(contact, 0.2 * pcss.metric("width_far_m"));
}

// A point sun: the path tracer's edges are steps, and PCSS's are its least kernel at every
// height, no wider than PCF 3x3's.
TEST_F(PenumbraExperimentTest, SunDiameterZeroGivesHardShadows) {
    const BenchRow pcss = run("pcss", "0"), pcf3 = run("pcf3x3", "0");
    for (const char* edge : {"contact", "mid", "far"}) {
        const std::string n = edge;
        EXPECT_LT(pcss.metric("ref_width_" + n + "_m"), 0.002) << edge; // about a pixel of the strip
        EXPECT_GT(pcss.metric("width_" + n + "_m"), 0.0) << edge;
        EXPECT_LT(pcss.metric("width_" + n + "_m"), 1.3 * pcf3.metric("width_" + n + "_m")) << edge;
    }
    EXPECT_NEAR(pcss.metric("width_far_m"), pcss.metric("width_contact_m"), 0.5 * pcss.metric("width_contact_m"));
}

// On the soft case (2 degrees) PCSS is closer to the path tracer than PCF 3x3: its widths by a
// factor of five (measured 8.5 against 45 mm mean error at 160x90), its visibility profiles by
// less (RMSE 0.079 against 0.110), because both blur the contact edge, whose true penumbra (4 mm)
// is under a texel, over their least kernel, and that strip dominates the RMSE.
TEST_F(PenumbraExperimentTest, PcssAgreesWithThePathTracerBetterThanPcf3x3OnASoftCase) {
    const BenchRow pcss = run("pcss", "2"), pcf3 = run("pcf3x3", "2");
    EXPECT_LT(pcss.metric("profile_rmse"), 0.85 * pcf3.metric("profile_rmse"));
    EXPECT_LT(pcss.metric("width_error_m"), 0.3 * pcf3.metric("width_error_m"));
}

} // namespace
} // namespace penumbra
