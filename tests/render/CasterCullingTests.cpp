// SPDX-License-Identifier: MIT
// Shadow-caster culling leaves out only casters whose shadow cannot reach the view: on a scene
// built to stress it (pillars outside the view whose shadows fall into it, pillars whose shadows
// fall away from it, casters behind the camera) the culled image equals the unculled one pixel for
// pixel with box PCF and with PCSS, and the pillars outside the view do shade it (removing them
// changes the image, so a culling that dropped them would fail). ShadowReach itself against
// boxes placed by hand.
#include "penumbra/hierarchy/Primitives.h"
#include "render/ShadowReach.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra {
namespace {

size_t differingBytes(const Image8& a, const Image8& b) {
    if (a.rgba.size() != b.rgba.size()) return a.rgba.size() + b.rgba.size();
    size_t n = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) n += a.rgba[i] != b.rgba[i];
    return n;
}

TEST(ShadowReach, CastersAboveTheViewReachItOthersDoNot) {
    // Camera at the origin looking down -z (60 degrees, 0.1..50); sun straight above; the map's
    // box spans x, z in [-40, 40] and y in [-1, 20].
    glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 50.0f);
    proj[1][1] *= -1.0f;
    const glm::mat4 viewProj = proj * glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    const glm::mat4 light = glm::ortho(-40.0f, 40.0f, -40.0f, 40.0f, -1.0f, 22.0f) *
                            glm::lookAt(glm::vec3(0, 21, 0), glm::vec3(0, 0, 0), glm::vec3(0, 0, 1));
    const ShadowReach reach(viewProj, light, glm::vec3(0.001f), true);
    ASSERT_FALSE(reach.empty());
    EXPECT_TRUE(reach.reaches({-1, 15, -11}, {1, 16, -9})) << "high above the view: its shadow falls into it";
    EXPECT_TRUE(reach.reaches({-1, -1, -11}, {1, 1, -9})) << "inside the view";
    EXPECT_FALSE(reach.reaches({-1, 15, 5}, {1, 16, 7})) << "above a point behind the camera";
    EXPECT_FALSE(reach.reaches({30, 0, -11}, {32, 5, -9})) << "far to the side";
    // At depth 10 below the view (y = -10) nothing is visible beyond the map's box bottom (-1),
    // and a caster below every visible receiver shadows none of them.
    EXPECT_FALSE(reach.reaches({-1, -20, -11}, {1, -19, -9})) << "under the map's box";
    const ShadowReach noDepth(viewProj, light, glm::vec3(0.001f), false);
    EXPECT_TRUE(noDepth.reaches({-1, -20, -11}, {1, -19, -9})) << "without the depth test only x and y count";
}

class CasterCulling : public HeadlessRenderTest {};

TEST_F(CasterCulling, TheCulledShadowImageEqualsTheUnculledOne) {
    createRender(160, 90);
    auto cube = mRender->createMesh(makeCube(1.0f), "cube");
    auto plane = mRender->createMesh(makePlane(60.0f, 60.0f, 1), "ground");
    ASSERT_TRUE(cube.ok() && plane.ok());
    const MaterialHandle grey = material({0.6f, 0.6f, 0.6f}, 0.3f, 32.0f);
    const MaterialHandle red = material({0.8f, 0.2f, 0.1f}, 0.5f, 64.0f);
    addObject(*plane, grey, {0, 0, 0});
    for (int i = -2; i <= 2; ++i) addObject(*cube, red, {2.0f * i, 0.5f, -1.0f});
    // The sun is low in +x: shadows run 8 units toward -x from these 8-unit pillars. Those just
    // right of the view throw theirs into it; those further right, left of the view or behind
    // the camera cannot.
    std::vector<Entity> intoView;
    for (int k = 0; k < 4; ++k)
        for (float x : {11.0f, 12.5f}) intoView.push_back(addObject(*cube, red, {x, 4.0f, -6.0f + 3.0f * k}, {0.6f, 8.0f, 0.6f}));
    for (int k = 0; k < 4; ++k) {
        addObject(*cube, red, {21.0f, 4.0f, -6.0f + 3.0f * k}, {0.6f, 8.0f, 0.6f});
        addObject(*cube, red, {-16.0f, 4.0f, -6.0f + 3.0f * k}, {0.6f, 8.0f, 0.6f});
        addObject(*cube, red, {-6.0f + 4.0f * k, 4.0f, 24.0f}, {0.6f, 8.0f, 0.6f});
    }
    const Entity camera = addCamera({0.0f, 6.0f, 10.0f}, {0.0f, 0.0f, 0.0f}, 40.0f);
    addSun({1.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 1.0f);

    for (int filter : {1, 5}) { // pcf3x3 (with the depth test), pcss (without, wider)
        SCOPED_TRACE(filter == 1 ? "pcf3x3" : "pcss");
        RenderSettings settings;
        settings.shadow.cacheStatic = false;
        settings.shadow.pcfRadius = filter;
        settings.shadow.casterCulling = false;
        renderOnce(camera, settings, {.display = true});
        const Image8 all = mRender->capturedDisplay();
        const PassDraws full = mRender->stats().passDraws[size_t(PassId::Shadow)];
        settings.shadow.casterCulling = true;
        renderOnce(camera, settings, {.display = true});
        const Image8 culled = mRender->capturedDisplay();
        const PassDraws some = mRender->stats().passDraws[size_t(PassId::Shadow)];
        const PassDraws scene = mRender->stats().passDraws[size_t(PassId::Scene)];
        EXPECT_EQ(differingBytes(all, culled), 0u) << "caster culling changed the image";
        EXPECT_EQ(full.culled, 0u);
        EXPECT_EQ(full.items, 1u + 5u + 8u + 12u);
        // R's light-space box is conservative: of the pillars whose shadows miss the view, those
        // behind the camera go for certain (those beside it lie inside that box here).
        EXPECT_GE(some.culled, 4u) << "the pillars behind the camera go";
        EXPECT_GE(some.items, 1u + 5u + 8u) << "the ground, the cubes in view and the pillars shading it stay";
        EXPECT_GT(some.items, scene.items) << "casters outside the view are kept";
    }
    // The pillars outside the view do shade it: without them the image changes.
    RenderSettings settings;
    settings.shadow.cacheStatic = false;
    renderOnce(camera, settings, {.display = true});
    const Image8 with = mRender->capturedDisplay();
    for (Entity e : intoView) mScene.destroyEntity(e);
    renderOnce(camera, settings, {.display = true});
    EXPECT_GT(differingBytes(with, mRender->capturedDisplay()), 100u) << "the scene does not test what it claims";
}

} // namespace
} // namespace penumbra
