// SPDX-License-Identifier: MIT
// Frustum culling removes only what the camera cannot see: the culled image equals the unculled
// one pixel for pixel on scenes built to stress it (boxes straddling every plane, boxes just
// outside, the camera inside a box, rotated and scaled objects), and the Frustum test itself
// against boxes placed by hand.
#include "penumbra/hierarchy/Primitives.h"
#include "render/Frustum.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

namespace penumbra {
namespace {

glm::mat4 vulkanPerspective(float fovDeg, float aspect, float nearPlane, float farPlane) {
    glm::mat4 p = glm::perspective(glm::radians(fovDeg), aspect, nearPlane, farPlane);
    p[1][1] *= -1.0f;
    return p;
}

TEST(Frustum, BoxesInsideStraddlingAndBeyondEachPlane) {
    const glm::mat4 vp = vulkanPerspective(60.0f, 1.0f, 0.1f, 100.0f) *
                         glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    const Frustum f(vp);
    EXPECT_TRUE(f.intersects({-1, -1, -11}, {1, 1, -9})) << "in front";
    EXPECT_FALSE(f.intersects({-1, -1, 1}, {1, 1, 3})) << "behind the camera";
    EXPECT_TRUE(f.intersects({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f})) << "the camera inside the box";
    EXPECT_FALSE(f.intersects({-1, -1, -103}, {1, 1, -101})) << "beyond the far plane";
    EXPECT_TRUE(f.intersects({-1, -1, -101}, {1, 1, -99})) << "straddling the far plane";
    // At distance 10 the half-width is tan(30 deg) * 10 = 5.77.
    EXPECT_FALSE(f.intersects({6.5f, -1, -11}, {8, 1, -9})) << "right of the view";
    EXPECT_TRUE(f.intersects({5.0f, -1, -11}, {8, 1, -9})) << "straddling the right plane";
    EXPECT_FALSE(f.intersects({-1, -8, -11}, {1, -6.5f, -9})) << "below the view";
    EXPECT_TRUE(f.intersects({-1, -8, -11}, {1, -5.0f, -9})) << "straddling the bottom plane";
}

TEST(Frustum, TransformedBoundsContainEveryTransformedCorner) {
    const glm::mat4 world = glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), {3, -2, 5}), 0.7f, glm::vec3(1, 2, 3)),
                                       glm::vec3(2.0f, 0.5f, -1.0f));
    glm::vec3 lo, hi;
    transformBounds(world, {-1, -2, -3}, {1, 2, 3}, lo, hi);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c{(i & 1) ? 1.0f : -1.0f, (i & 2) ? 2.0f : -2.0f, (i & 4) ? 3.0f : -3.0f};
        const glm::vec3 w = glm::vec3(world * glm::vec4(c, 1.0f));
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(w[a], lo[a] - 1e-4f);
            EXPECT_LE(w[a], hi[a] + 1e-4f);
        }
    }
}

class FrustumCulling : public HeadlessRenderTest {};

TEST_F(FrustumCulling, TheCulledImageEqualsTheUnculledOne) {
    createRender(160, 90);
    auto cube = mRender->createMesh(makeCube(1.0f), "cube");
    auto sphere = mRender->createMesh(makeUvSphere(0.5f, 16, 8), "sphere");
    auto plane = mRender->createMesh(makePlane(40.0f, 40.0f, 1), "ground");
    ASSERT_TRUE(cube.ok() && sphere.ok() && plane.ok());
    const MaterialHandle grey = material({0.6f, 0.6f, 0.6f}, 0.3f, 32.0f);
    const MaterialHandle red = material({0.8f, 0.2f, 0.1f}, 0.5f, 64.0f);
    MaterialDesc inside;
    inside.name = "seen from inside";
    inside.cull = CullMode::None;
    inside.baseColor = {0.2f, 0.5f, 0.9f, 1.0f};
    auto insideMaterial = mRender->createMaterial(inside);
    ASSERT_TRUE(insideMaterial.ok());
    addObject(*plane, grey, {0, 0, 0});
    // A grid of cubes and spheres around and behind the camera: many straddle the side planes,
    // many lie just beyond them, half are behind.
    for (int i = -12; i <= 12; ++i)
        for (int j = -12; j <= 12; ++j)
            addObject((i + j) % 2 ? *cube : *sphere, (i * j) % 3 ? grey : red, {1.5f * i, 0.6f, 1.5f * j},
                      glm::vec3(0.8f + 0.05f * float((i + 12) % 5)));
    // The camera stands inside this (two-sided) box, which must stay.
    addObject(*cube, *insideMaterial, {0.0f, 1.5f, 6.0f}, glm::vec3(3.0f, 2.0f, 3.0f));
    const Entity camera = addCamera({0.0f, 1.5f, 6.0f}, {2.0f, 0.5f, -4.0f}, 60.0f);
    addSun({0.3f, 0.8f, 0.4f}, glm::vec3(1.0f), 1.0f);

    RenderSettings settings;
    settings.frustumCulling = false;
    renderOnce(camera, settings, {.display = true});
    const Image8 all = mRender->capturedDisplay();
    EXPECT_EQ(mRender->stats().drawsCulled, 0u);
    settings.frustumCulling = true;
    renderOnce(camera, settings, {.display = true});
    const Image8 culled = mRender->capturedDisplay();
    EXPECT_GT(mRender->stats().drawsCulled, 300u) << "most of the 627 draws are outside the view";
    ASSERT_EQ(all.rgba.size(), culled.rgba.size());
    size_t differing = 0;
    for (size_t i = 0; i < all.rgba.size(); ++i) differing += all.rgba[i] != culled.rgba[i];
    EXPECT_EQ(differing, 0u) << "culling removed something visible";
}

} // namespace
} // namespace penumbra
