// SPDX-License-Identifier: MIT
// The shadows bench experiment end to end at a small size: BenchContext + the registered
// experiment on lavapipe, metrics checked for sanity and for converging with resolution.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"

#include <gtest/gtest.h>

#include <cmath>

namespace penumbra {
namespace {

using Case = std::vector<std::pair<std::string, std::string>>;

std::string setting(const Case& c, const std::string& key) {
    for (const auto& [k, v] : c)
        if (k == key) return v;
    return {};
}

Case withResolution(Case c, const std::string& resolution) {
    for (auto& [k, v] : c)
        if (k == "shadow.resolution") v = resolution;
    return c;
}

class ShadowExperimentTest : public ::testing::Test {
protected:
    void SetUp() override {
        mLog.setEchoLevel(LogLevel::Warning);
        auto render = RenderContext::create({.width = 96, .height = 64, .validation = true}, mLog);
        ASSERT_TRUE(render.ok()) << render.error().message;
        mRender = std::move(*render);
        for (auto& e : mExperiments = makeExperiments())
            if (e->name() == "shadows") mExperiment = e.get();
        ASSERT_NE(mExperiment, nullptr);
        mOptions.quick = true;
        mOptions.warmupFrames = 1;
        mOptions.measuredFrames = 2;
    }
    void TearDown() override {
        if (!mRender) return;
        mRender->waitIdle();
        EXPECT_EQ(mRender->validationMessageCount(), 0u) << "validation messages were reported (see the log above)";
    }
    BenchRow runCase(BenchContext& context, const Case& c) {
        BenchRow row;
        row.settings = c;
        const Status applied = context.applyCase(c);
        EXPECT_TRUE(applied.ok()) << applied.error().message;
        const Status ran = mExperiment->run(context, row);
        EXPECT_TRUE(ran.ok()) << ran.error().message;
        return row;
    }

    Log mLog;
    std::unique_ptr<RenderContext> mRender;
    std::vector<std::unique_ptr<Experiment>> mExperiments;
    Experiment* mExperiment = nullptr;
    BenchOptions mOptions;
};

TEST_F(ShadowExperimentTest, QuickCasesGiveSaneMetricsThatConvergeWithResolution) {
    BenchContext context(mLog, *mRender, mOptions);
    const Status setUp = mExperiment->setUp(context);
    ASSERT_TRUE(setUp.ok()) << setUp.error().message;
    const auto cases = mExperiment->cases(true);
    ASSERT_FALSE(cases.empty());
    double hard256 = -1.0;
    Case hardCase;
    for (const Case& c : cases) {
        const BenchRow row = runCase(context, c);
        for (const char* name : {"misclassification", "rmse_hdr", "psnr_hdr", "ssim"})
            EXPECT_TRUE(std::isfinite(row.metric(name))) << name;
        const double mis = row.metric("misclassification");
        EXPECT_GE(mis, 0.0);
        EXPECT_LE(mis, 1.0);
        EXPECT_GE(row.metric("rmse_hdr"), 0.0);
        EXPECT_LE(row.metric("ssim"), 1.0);
        EXPECT_GT(row.gpuTotalMedianMs, 0.0);
        if (setting(c, "shadow.filter") == "hard" && setting(c, "shadow.resolution") == "256") {
            hard256 = mis;
            hardCase = c;
        }
    }
    ASSERT_GE(hard256, 0.0) << "the quick cases lack hard filtering at 256";
    const BenchRow fine = runCase(context, withResolution(hardCase, "2048"));
    EXPECT_LT(fine.metric("misclassification"), hard256);
    // Most of the 256-texel error is the shadow edges' aliasing, which 8x the resolution removes.
    EXPECT_LT(fine.metric("misclassification"), 0.5 * hard256);
    mExperiment->tearDown(context);
}

} // namespace
} // namespace penumbra

namespace penumbra {
namespace {

// shadow-bias's peter-panning gap resolves what bias does at a contact edge: without constant
// bias the thin slab's shadow starts at its edge, and a large constant bias pushes it off
// (the box alone gave 0 m for every bias: its occluding face is 2 m above the ground).
TEST(ShadowBiasExperimentTest, TheContactGapGrowsWithConstantBias) {
    Log log;
    log.setEchoLevel(LogLevel::Warning);
    auto render = RenderContext::create({.width = 160, .height = 90, .validation = true}, log);
    ASSERT_TRUE(render.ok()) << render.error().message;
    auto experiments = makeExperiments();
    Experiment* bias = nullptr;
    for (auto& e : experiments)
        if (e->name() == "shadow-bias") bias = e.get();
    ASSERT_NE(bias, nullptr);
    BenchOptions options;
    options.quick = true;
    options.warmupFrames = 1;
    options.measuredFrames = 1;
    BenchContext context(log, **render, options);
    ASSERT_TRUE(bias->setUp(context).ok());
    auto gapWith = [&](const char* constantBias) {
        BenchRow row;
        row.settings = {{"sun.elevation", "45"}, {"shadow.constantBias", constantBias}, {"shadow.slopeBias", "1.5"},
                        {"shadow.normalOffset", "0.75"}, {"shadow.filter", "hard"}, {"shadow.cache", "false"},
                        {"debug.view", "shadow"}};
        EXPECT_TRUE(context.applyCase(row.settings).ok());
        EXPECT_TRUE(bias->run(context, row).ok());
        return row.metric("peter_panning_gap_m");
    };
    const double attached = gapWith("0"), detached = gapWith("20");
    EXPECT_LT(attached, 0.02) << "no constant bias: the shadow starts within a pixel or two of the edge";
    EXPECT_GT(detached, 0.05) << "20 texels of constant bias must detach the slab's shadow";
    bias->tearDown(context);
    (*render)->waitIdle();
    EXPECT_EQ((*render)->validationMessageCount(), 0u);
}

} // namespace
} // namespace penumbra
