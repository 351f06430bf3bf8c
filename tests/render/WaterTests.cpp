// SPDX-License-Identifier: MIT
// GPU Gerstner vertices (written by the vertex stage itself, water_capture.vert) against the
// CPU formula in src/core/Gerstner.cpp.
#include "penumbra/core/Gerstner.h"
#include "penumbra/hierarchy/Primitives.h"
#include "support/HeadlessFixture.h"

#include "interop.h"

namespace penumbra {
namespace {

class Water : public HeadlessRenderTest {};

TEST_F(Water, VertexStagePositionsEqualTheCpuFormula) {
    createRender(64, 48);
    const MeshData grid = makePlane(20.0f, 20.0f, 48);
    auto mesh = mRender->createMesh(grid, "water");
    ASSERT_TRUE(mesh.ok());
    MaterialDesc d;
    d.vertexShader = "water_capture.vert";
    d.fragmentShader = "water.frag";
    d.cull = CullMode::None;
    d.vertexLayout = VertexLayout::PositionOnly;
    auto material = mRender->createMaterial(d);
    ASSERT_TRUE(material.ok()) << material.error().message;
    Entity sea = addObject(*mesh, *material, {0, 0, 0});
    mScene.get<Render>(sea)->castShadows = false;
    addSun({0.3f, 0.7f, 0.2f}, glm::vec3(1.0f), 1.5f);
    Entity cam = addCamera({0, 8, 14}, {0, 0, 0});
    RenderSettings settings;
    for (auto [steepness, clamp, time] : {std::tuple{0.8f, true, 1.25}, std::tuple{1.5f, false, 7.5}}) {
        settings.water.steepness = steepness;
        settings.water.clampSteepness = clamp;
        renderOnce(cam, settings, {.vertexPositions = uint32_t(grid.vertices.size())}, time);
        const auto& gpu = mRender->capturedPositions();
        ASSERT_EQ(gpu.size(), grid.vertices.size());
        float worst = 0.0f;
        for (size_t i = 0; i < grid.vertices.size(); ++i) {
            const glm::vec3 rest = grid.vertices[i].position;
            const glm::vec3 cpu = gerstnerPosition(settings.water, {rest.x, rest.z}, float(time));
            worst = std::max(worst, glm::length(glm::vec3(gpu[i]) - cpu));
        }
        EXPECT_LE(worst, 1e-4f) << "steepness " << steepness << " clamp " << clamp << " t " << time;
    }
}

TEST_F(Water, WaterSceneRendersAndMovesWithTime) {
    createRender(96, 64);
    auto grid = mRender->createMesh(makePlane(40.0f, 40.0f, 64), "water");
    MaterialDesc d;
    d.vertexShader = "water.vert";
    d.fragmentShader = "water.frag";
    d.cull = CullMode::None;
    d.vertexLayout = VertexLayout::PositionOnly;
    auto material = mRender->createMaterial(d);
    ASSERT_TRUE(grid.ok() && material.ok());
    Entity sea = addObject(*grid, *material, {0, 0, 0});
    mScene.get<Render>(sea)->castShadows = false;
    addSun({0.2f, 0.5f, -0.8f}, glm::vec3(1.0f), 2.0f);
    Entity cam = addCamera({0, 4, 12}, {0, 0, -10});
    renderOnce(cam, RenderSettings{}, {.display = true}, 0.0);
    const Image8 first = mRender->capturedDisplay();
    renderOnce(cam, RenderSettings{}, {.display = true}, 0.5);
    const Image8& second = mRender->capturedDisplay();
    size_t changed = 0;
    for (size_t i = 0; i < first.rgba.size(); i += 4) changed += first.rgba[i] != second.rgba[i] ? 1 : 0;
    EXPECT_GT(changed, first.rgba.size() / 4 / 10) << "the surface must move with time";
}

// The water takes PCSS shadows: a box above it darkens the surface below as it does with PCF.
TEST_F(Water, WaterTakesPcssShadows) {
    createRender(96, 64);
    auto grid = mRender->createMesh(makePlane(40.0f, 40.0f, 64), "water");
    auto box = mRender->createMesh(makeCube(2.0f), "box");
    MaterialDesc d;
    d.vertexShader = "water.vert";
    d.fragmentShader = "water.frag";
    d.cull = CullMode::None;
    d.vertexLayout = VertexLayout::PositionOnly;
    auto water = mRender->createMaterial(d);
    ASSERT_TRUE(grid.ok() && box.ok() && water.ok());
    Entity sea = addObject(*grid, *water, {0, 0, 0});
    mScene.get<Render>(sea)->castShadows = false;
    // The box (x 2..4, y 0.5..2.5) shades x -0.5..3.5 under a 45-degree sun from +X; the middle
    // of the image looks at x = 0.5, in its shadow and beside it.
    addObject(*box, material({0.5f, 0.5f, 0.5f}, 0.0f, 8.0f), {3.0f, 1.5f, 0.0f});
    addSun({1.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 2.0f);
    Entity cam = addCamera({0.5f, 10.0f, 3.0f}, {0.5f, 0.0f, 0.0f});
    auto meanRed = [&](const RenderSettings& s) {
        renderOnce(cam, s, {.hdr = true}, 0.0);
        const ImageF& hdr = mRender->capturedHdr();
        double sum = 0.0;
        for (uint32_t y = mHeight / 2 - 4; y < mHeight / 2 + 4; ++y)
            for (uint32_t x = mWidth / 2 - 4; x < mWidth / 2 + 4; ++x) sum += hdr.at(x, y).r;
        return sum / 64.0;
    };
    RenderSettings s;
    s.sky.enabled = false;
    s.shadow.enabled = false;
    const double unshadowed = meanRed(s);
    s.shadow.enabled = true;
    s.shadow.pcfRadius = PENUMBRA_SHADOW_PCSS;
    const double pcss = meanRed(s);
    s.shadow.pcfRadius = 1;
    const double pcf = meanRed(s);
    EXPECT_LT(pcss, 0.9 * unshadowed);
    EXPECT_NEAR(pcss, pcf, 0.02 * unshadowed);
}

} // namespace
} // namespace penumbra
