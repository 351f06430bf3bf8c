// SPDX-License-Identifier: MIT
// The floor micro-benchmarks do the work they claim, as the device's own pipeline statistics
// count it, validation clean; and a pass's floor is the sum of its counts at the unit costs.
#include "bench/FloorModel.h"
#include "support/HeadlessFixture.h"

namespace penumbra {
namespace {

class FloorProbe : public HeadlessRenderTest {};

// Lavapipe counts fragment invocations per 4x4 block a triangle touches, so a screen-covering
// triangle counts the blocks along its long edge beyond the screen too (~12 % at 64x32).
void expectFragments(uint64_t counted, uint64_t pixels, const char* what) {
    EXPECT_GE(counted, pixels) << what;
    EXPECT_LE(double(counted), 1.15 * double(pixels)) << what;
}

TEST_F(FloorProbe, EachCaseDoesTheWorkItNames) {
    createRender(64, 32);
    auto vertices = mRender->measureFloor({FloorKind::Vertices, FloorFormat::FullVertex, 3000, 64, 32}, 2);
    ASSERT_TRUE(vertices.ok()) << vertices.error().message;
    ASSERT_TRUE(vertices->counters.valid) << "lavapipe offers pipeline statistics";
    EXPECT_EQ(vertices->ms.size(), 2u);
    EXPECT_EQ(vertices->counters.vertexShaderInvocations, 3000u);
    EXPECT_EQ(vertices->counters.fragmentShaderInvocations, 0u) << "degenerate triangles rasterize nothing";

    auto layers = mRender->measureFloor({FloorKind::DepthLayers, FloorFormat::D16, 5, 64, 32}, 1);
    ASSERT_TRUE(layers.ok()) << layers.error().message;
    expectFragments(layers->counters.fragmentShaderInvocations, 5u * 64u * 32u, "every layer covers every pixel");

    auto colour = mRender->measureFloor({FloorKind::ColorLayers, FloorFormat::Rgba16f, 3, 64, 32}, 1);
    ASSERT_TRUE(colour.ok()) << colour.error().message;
    expectFragments(colour->counters.fragmentShaderInvocations, 3u * 64u * 32u, "colour layers");

    for (FloorFormat f : {FloorFormat::D16, FloorFormat::Rgba16f, FloorFormat::Rgba8}) {
        auto fetches = mRender->measureFloor({FloorKind::Fetches, f, 4, 64, 32}, 1);
        ASSERT_TRUE(fetches.ok()) << fetches.error().message;
        expectFragments(fetches->counters.fragmentShaderInvocations, 64u * 32u, "one fetching layer");
    }
    auto load = mRender->measureFloor({FloorKind::LoadColor, FloorFormat::Rgba8, 1, 64, 32}, 1);
    ASSERT_TRUE(load.ok()) << load.error().message;
    for (FloorKind k : {FloorKind::Triangles, FloorKind::CulledTriangles}) {
        auto t = mRender->measureFloor({k, FloorFormat::D16, 200, 64, 32}, 1);
        ASSERT_TRUE(t.ok()) << t.error().message;
        EXPECT_EQ(t->counters.vertexShaderInvocations, 600u);
    }
    auto draws = mRender->measureFloor({FloorKind::Draws, FloorFormat::D16, 50, 64, 32}, 1);
    ASSERT_TRUE(draws.ok()) << draws.error().message;
    EXPECT_EQ(draws->counters.vertexShaderInvocations, 150u) << "50 draws of one triangle";
    EXPECT_FALSE(mRender->measureFloor({FloorKind::Fetches, FloorFormat::D32, 4, 64, 32}, 1).ok())
        << "a fetch of a format the probe has no texture for is an error, not a crash";
}

TEST(FloorModel, APassFloorIsItsCountsAtTheUnitCosts) {
    UnitCosts u;
    u.vertexPosition = 10.0;
    u.vertexFull = 20.0;
    u.triangle = 100.0;
    u.culledTriangle = 40.0;
    u.depthFragment = 1.0;
    PassCounters k;
    k.vertexShaderInvocations = 1000;
    k.clippingPrimitives = 2000;
    k.fragmentShaderInvocations = 1'000'000;
    // 1000 x 20 + 2000 x (0.5 x 100 + 0.5 x 40) + 1e6 x 3 ns = 3.16 ms
    EXPECT_NEAR(passFloorMs(u, k, {.fullVertex = true, .culledShare = 0.5, .fragmentCost = 3.0}), 3.16, 1e-9);
    // Position only, nothing culled, a depth-only pass's fragments given separately.
    EXPECT_NEAR(passFloorMs(u, k, {.fullVertex = false, .depthOnlyFragments = 5e5}), (1e4 + 2e5 + 5e5) * 1e-6, 1e-9);
}

TEST(FloorModel, UnitCostsAreTheSlopeBetweenTwoSizes) {
    // 2 ms of fixed cost plus 50 ns a vertex: the slope finds the 50 and drops the 2.
    std::vector<FloorSample> samples{
        {{FloorKind::Vertices, FloorFormat::PositionOnly, 30000, 8, 8}, 2.0 + 30000 * 50e-6, {}},
        {{FloorKind::Vertices, FloorFormat::PositionOnly, 90000, 8, 8}, 2.0 + 90000 * 50e-6, {}},
        {{FloorKind::DepthLayers, FloorFormat::D16, 1, 100, 10}, 1.0 + 1000 * 2e-6, {}},
        {{FloorKind::DepthLayers, FloorFormat::D16, 9, 100, 10}, 1.0 + 9000 * 2e-6, {}},
    };
    const UnitCosts u = unitCostsFrom(samples);
    EXPECT_NEAR(u.vertexPosition, 50.0, 1e-6);
    EXPECT_NEAR(u.depthFragment, 2.0, 1e-6);
    EXPECT_EQ(u.triangle, 0.0) << "no samples: no cost";
}

} // namespace
} // namespace penumbra
