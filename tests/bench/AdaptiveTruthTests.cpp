// SPDX-License-Identifier: MIT
// AdaptiveTruth's disk cache: a second run of the same truth reads every batch instead of tracing
// it and gets the same image bit for bit; a different scene is not served from it.
#include "bench/AdaptiveTruth.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <string>

namespace penumbra {
namespace {

ReferenceScene sphereOnPlane(float albedo) {
    ReferenceScene scene;
    scene.spheres.push_back({.centre = {0.0f, 1.0f, 0.0f}, .radius = 1.0f, .material = {.albedo = glm::vec3(albedo)}});
    scene.planes.push_back({.height = 0.0f, .material = {.albedo = glm::vec3(0.5f)}});
    scene.sun = {.toSun = glm::normalize(glm::vec3(0.4f, 1.0f, 0.3f)), .intensity = 2.0f};
    scene.ambient = glm::vec3(0.3f);
    scene.view = glm::lookAt(glm::vec3(0.0f, 2.0f, 6.0f), glm::vec3(0.0f, 0.8f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    scene.proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
    scene.proj[1][1] *= -1.0f;
    return scene;
}

TEST(AdaptiveTruth, ASecondRunReadsEveryBatchFromTheCacheAndGetsTheSameImage) {
    const std::string folder = ::testing::TempDir() + "penumbra-adaptive-truth-cache";
    std::filesystem::remove_all(folder);
    const ReferenceCache cache(folder);
    const PathTracerOptions options{.width = 24, .height = 24, .threads = 2};
    const metrics::PixelMask all(24 * 24, 1);
    // An error the truth can only meet with more samples: the refinement adds batches.
    const auto error = [](const PathTracedImage&) { return 1e-3; };

    const ReferenceScene scene = sphereOnPlane(0.7f);
    auto tracer = PathTracer::create(scene);
    ASSERT_TRUE(tracer) << tracer.error().message;
    AdaptiveTruth first(**tracer, options, 4, 16, {&cache, &scene});
    first.refine(error, all);
    ASSERT_GT(first.batches(), 1u);
    EXPECT_EQ(first.cachedBatches(), 0u);

    AdaptiveTruth second(**tracer, options, 4, 16, {&cache, &scene});
    second.refine(error, all);
    EXPECT_EQ(second.batches(), first.batches());
    EXPECT_EQ(second.cachedBatches(), second.batches());
    EXPECT_EQ(second.samples(), first.samples());
    EXPECT_EQ(second.image().mean.rgba, first.image().mean.rgba);
    EXPECT_EQ(second.image().standardError.rgba, first.image().standardError.rgba);

    // Another scene (a darker sphere) has keys of its own.
    const ReferenceScene other = sphereOnPlane(0.2f);
    auto otherTracer = PathTracer::create(other);
    ASSERT_TRUE(otherTracer) << otherTracer.error().message;
    AdaptiveTruth third(**otherTracer, options, 4, 4, {&cache, &other});
    EXPECT_EQ(third.cachedBatches(), 0u);
    EXPECT_NE(third.image().mean.rgba, first.image().mean.rgba);
    std::filesystem::remove_all(folder);
}

} // namespace
} // namespace penumbra
