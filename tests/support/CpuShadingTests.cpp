// SPDX-License-Identifier: MIT
#include "support/CpuShading.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace penumbra {
namespace {

constexpr float kEps = 1e-5f;

void expectVecNear(glm::vec3 actual, glm::vec3 expected, float eps = kEps) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

TEST(CpuShadingTest, SphereHitsNearestPositiveRoot) {
    std::optional<float> outside = intersectSphere({{0, 0, 5}, {0, 0, -1}}, glm::vec3(0.0f), 1.0f);
    ASSERT_TRUE(outside);
    EXPECT_NEAR(*outside, 4.0f, kEps);

    std::optional<float> inside = intersectSphere({{0, 0, 0}, {0, 0, -1}}, glm::vec3(0.0f), 1.0f);
    ASSERT_TRUE(inside);
    EXPECT_NEAR(*inside, 1.0f, kEps);

    std::optional<float> offset = intersectSphere({{3, 0.6f, 0}, {-1, 0, 0}}, {0, 0, 0}, 1.0f);
    ASSERT_TRUE(offset);
    EXPECT_NEAR(*offset, 2.2f, kEps); // chord half-width sqrt(1 - 0.36) = 0.8

    std::optional<float> scaledDirection = intersectSphere({{0, 0, 5}, {0, 0, -2}}, glm::vec3(0.0f), 1.0f);
    ASSERT_TRUE(scaledDirection);
    EXPECT_NEAR(*scaledDirection, 2.0f, kEps);

    EXPECT_FALSE(intersectSphere({{0, 2, 5}, {0, 0, -1}}, glm::vec3(0.0f), 1.0f));
    EXPECT_FALSE(intersectSphere({{0, 0, -5}, {0, 0, -1}}, glm::vec3(0.0f), 1.0f));
}

TEST(CpuShadingTest, PlaneYHitFromBothSides) {
    std::optional<float> above = intersectPlaneY({{0, 5, 0}, glm::normalize(glm::vec3(1, -1, 0))}, 1.0f);
    ASSERT_TRUE(above);
    EXPECT_NEAR(*above, 4.0f * std::sqrt(2.0f), kEps);

    std::optional<float> below = intersectPlaneY({{0, -3, 0}, {0, 1, 0}}, 0.0f);
    ASSERT_TRUE(below);
    EXPECT_NEAR(*below, 3.0f, kEps);

    EXPECT_FALSE(intersectPlaneY({{0, 5, 0}, {1, 0, 0}}, 0.0f));
    EXPECT_FALSE(intersectPlaneY({{0, 5, 0}, {0, 1, 0}}, 0.0f));
}

TEST(CpuShadingTest, AxisAlignedBoxHitAndNormal) {
    glm::vec3 normal(0.0f);
    std::optional<float> t = intersectBox({{0, 0, 5}, {0, 0, -1}}, glm::mat4(1.0f), glm::vec3(1.0f), &normal);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 4.0f, kEps);
    expectVecNear(normal, {0, 0, 1});
    EXPECT_FALSE(intersectBox({{0, 1.5f, 5}, {0, 0, -1}}, glm::mat4(1.0f), glm::vec3(1.0f)));
    EXPECT_FALSE(intersectBox({{0, 0, 5}, {0, 0, 1}}, glm::mat4(1.0f), glm::vec3(1.0f)));
}

TEST(CpuShadingTest, TransformedBoxHitsInWorldSpace) {
    // Local half extents (1,2,3) after scale; a 90 degree turn about y maps local z to world x,
    // so the world box spans x -1..5, y -2..2, z -1..1.
    glm::mat4 world = glm::translate(glm::mat4(1.0f), {2, 0, 0}) *
                      glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 1, 0}) *
                      glm::scale(glm::mat4(1.0f), {1, 2, 3});
    glm::vec3 half(1.0f);
    glm::vec3 normal(0.0f);

    std::optional<float> fromX = intersectBox({{10, 0, 0}, {-1, 0, 0}}, world, half, &normal);
    ASSERT_TRUE(fromX);
    EXPECT_NEAR(*fromX, 5.0f, kEps);
    expectVecNear(normal, {1, 0, 0});

    std::optional<float> fromY = intersectBox({{2, 10, 0}, {0, -1, 0}}, world, half, &normal);
    ASSERT_TRUE(fromY);
    EXPECT_NEAR(*fromY, 8.0f, kEps);
    expectVecNear(normal, {0, 1, 0});

    std::optional<float> fromZ = intersectBox({{2, 0, 10}, {0, 0, -1}}, world, half, &normal);
    ASSERT_TRUE(fromZ);
    EXPECT_NEAR(*fromZ, 9.0f, kEps);
    expectVecNear(normal, {0, 0, 1});

    std::optional<float> fromInside = intersectBox({{2, 0, 0}, {1, 0, 0}}, world, half, &normal);
    ASSERT_TRUE(fromInside);
    EXPECT_NEAR(*fromInside, 3.0f, kEps);
    expectVecNear(normal, {1, 0, 0});

    EXPECT_FALSE(intersectBox({{2, 3, 10}, {0, 0, -1}}, world, half));
}

TEST(CpuShadingTest, BoxNormalUsesInverseTransposeUnderNonUniformScale) {
    // Rotating 45 degrees about z then stretching x by 2 tilts the local +x face normal to (1,2,0)/sqrt5.
    glm::mat4 world = glm::scale(glm::mat4(1.0f), {2, 1, 1}) *
                      glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), {0, 0, 1});
    glm::vec3 faceCentre(std::sqrt(2.0f), std::sqrt(0.5f), 0.0f);
    glm::vec3 expectedNormal = glm::normalize(glm::vec3(1, 2, 0));
    glm::vec3 normal(0.0f);
    std::optional<float> t = intersectBox({faceCentre + 10.0f * expectedNormal, -expectedNormal}, world,
                                          glm::vec3(1.0f), &normal);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 10.0f, 1e-4f);
    expectVecNear(normal, expectedNormal);
}

class CameraRayTest : public ::testing::Test {
protected:
    static constexpr uint32_t kSize = 101; // odd, so pixel 50 is the exact centre
    void SetUp() override {
        glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
        glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
        proj[1][1] *= -1.0f;
        mViewProj = proj * view;
        mInvViewProj = glm::inverse(mViewProj);
    }
    glm::mat4 mViewProj{1.0f};
    glm::mat4 mInvViewProj{1.0f};
};

TEST_F(CameraRayTest, CentrePixelLooksAlongViewDirectionFromNearPlane) {
    Ray ray = cameraRay(mInvViewProj, 50, 50, kSize, kSize);
    expectVecNear(ray.direction, {0, 0, -1});
    expectVecNear(ray.origin, {0, 0, 4.9f}, 1e-4f);
    EXPECT_NEAR(glm::length(ray.direction), 1.0f, kEps);
}

TEST_F(CameraRayTest, RowZeroPointsUpAndColumnZeroLeft) {
    Ray top = cameraRay(mInvViewProj, 50, 0, kSize, kSize);
    EXPECT_GT(top.direction.y, 0.0f);
    // Pixel centre half a pixel inside the frustum edge.
    float expectedSlope = std::tan(glm::radians(30.0f)) * (100.0f / 101.0f);
    EXPECT_NEAR(top.direction.y / -top.direction.z, expectedSlope, 1e-5f);

    EXPECT_LT(cameraRay(mInvViewProj, 50, kSize - 1, kSize, kSize).direction.y, 0.0f);
    EXPECT_LT(cameraRay(mInvViewProj, 0, 50, kSize, kSize).direction.x, 0.0f);
    EXPECT_GT(cameraRay(mInvViewProj, kSize - 1, 50, kSize, kSize).direction.x, 0.0f);
}

TEST_F(CameraRayTest, RayPassesThroughThePointThatProjectsToItsPixel) {
    glm::vec3 point(0.7f, -0.4f, -2.0f);
    glm::vec4 clip = mViewProj * glm::vec4(point, 1.0f);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    glm::vec2 pixel = (ndc * 0.5f + 0.5f) * float(kSize) - 0.5f;
    Ray ray = cameraRay(mInvViewProj, uint32_t(std::lround(pixel.x)), uint32_t(std::lround(pixel.y)), kSize, kSize);
    glm::vec3 toPoint = glm::normalize(point - ray.origin);
    EXPECT_GT(glm::dot(toPoint, ray.direction), std::cos(glm::radians(60.0f / 101.0f)));
    EXPECT_GT(ndc.y, 0.0f); // below the view centre is towards the bottom row in Vulkan NDC
}

TEST(CpuShadingTest, BlinnPhongMatchesHandComputedValue) {
    BlinnPhongInput in;
    in.normal = {0, 2, 0};      // deliberately unnormalised
    in.toLight = {0, 3, 3};
    in.toViewer = {0, 1, 0};
    in.albedo = {0.5f, 0.25f, 1.0f};
    in.sunColor = {1, 1, 1};
    in.ambientColor = {0.1f, 0.2f, 0.3f};
    in.sunIntensity = 2.0f;
    in.specularStrength = 0.5f;
    in.shininess = 2.0f;
    in.shadow = 0.5f;
    // ndl = cos45 = 0.7071068, N.H = cos22.5 = 0.9238795, squared = 0.8535534.
    expectVecNear(blinnPhong(in), {0.8303301f, 0.6535534f, 1.4338835f});

    in.shadow = 0.0f;
    expectVecNear(blinnPhong(in), {0.05f, 0.05f, 0.3f});

    in.shadow = 1.0f;
    in.toLight = {0, -1, 0};
    in.toViewer = {0, 1, 1};
    expectVecNear(blinnPhong(in), {0.05f, 0.05f, 0.3f}); // lit from behind: no specular either
}

TEST(CpuShadingTest, ToneMappersAtKnownValues) {
    EXPECT_NEAR(acesNarkowicz(1.0f), 2.54f / 3.16f, 1e-6f);
    EXPECT_NEAR(acesNarkowicz(1.0f), 0.8037975f, 1e-6f);
    EXPECT_NEAR(acesNarkowicz(2.0f), 10.1f / 11.04f, 1e-6f);
    EXPECT_EQ(acesNarkowicz(0.0f), 0.0f);
    EXPECT_EQ(acesNarkowicz(-0.01f), 0.0f);
    EXPECT_EQ(acesNarkowicz(1000.0f), 1.0f);

    // x(1 + x/w^2)/(1 + x) with w = 4: x = 1 -> 1.0625/2, x = w -> 1.
    expectVecNear(reinhardExtended({1.0f, 4.0f, 0.0f}, 4.0f), {0.53125f, 1.0f, 0.0f});
    expectVecNear(reinhardExtended(glm::vec3(1.0f), 2.0f), glm::vec3(0.625f));
}

TEST(CpuShadingTest, SrgbTransferFunctions) {
    EXPECT_NEAR(linearToSrgb(0.5f), 0.7353569f, 1e-6f);
    EXPECT_NEAR(linearToSrgb(0.001f), 0.01292f, 1e-7f);
    EXPECT_NEAR(linearToSrgb(1.0f), 1.0f, 1e-6f);
    EXPECT_EQ(linearToSrgb(0.0f), 0.0f);
    EXPECT_NEAR(srgbToLinear(0.5f), 0.2140411f, 1e-6f);
    EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-8f);
    EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-6f);
    for (float v : {0.0f, 0.002f, 0.0031308f, 0.01f, 0.18f, 0.5f, 0.9f, 1.0f})
        EXPECT_NEAR(srgbToLinear(linearToSrgb(v)), v, 1e-6f) << v;
}

TEST(CpuShadingTest, ToUnorm8RoundsAndClamps) {
    EXPECT_EQ(toUnorm8(0.0f), 0);
    EXPECT_EQ(toUnorm8(0.2f), 51);
    EXPECT_EQ(toUnorm8(0.5f), 128);
    EXPECT_EQ(toUnorm8(1.0f), 255);
    EXPECT_EQ(toUnorm8(1.7f), 255);
    EXPECT_EQ(toUnorm8(-0.3f), 0);
    EXPECT_EQ(toUnorm8(std::nanf("")), 0);
}

TEST(CpuShadingTest, DisplayedColorAppliesExposureThenAcesThenSrgb) {
    glm::vec3 shown = displayedColor({1.0f, 0.0f, 0.5f}, 1.0f);
    EXPECT_NEAR(shown.r, linearToSrgb(10.1f / 11.04f), 1e-6f);
    EXPECT_EQ(shown.g, 0.0f);
    EXPECT_NEAR(shown.b, linearToSrgb(0.8037975f), 1e-6f);
    expectVecNear(displayedColor(glm::vec3(2.0f), -1.0f), glm::vec3(linearToSrgb(0.8037975f)));
}

} // namespace
} // namespace penumbra
