// SPDX-License-Identifier: MIT
#include "reference/ReferenceCache.h"

#include "reference/AnalyticScenes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace penumbra {
namespace {

ReferenceScene smallScene() {
    ReferenceScene scene;
    ReferenceMaterial m;
    m.albedo = {0.6f, 0.5f, 0.4f};
    scene.planes.push_back({0.0f, m, true});
    scene.spheres.push_back({{0.0f, 1.0f, 0.0f}, 1.0f, m, true});
    scene.sun.toSun = glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f));
    scene.ambient = glm::vec3(0.2f);
    analytic::setCamera(scene, {0.0f, 2.0f, 5.0f}, {0.0f, 0.5f, 0.0f}, 50.0f, 1.0f);
    return scene;
}

PathTracerOptions smallOptions() {
    PathTracerOptions o;
    o.width = 16;
    o.height = 12;
    o.samplesPerPixel = 4;
    o.threads = 2;
    return o;
}

std::string scratchFolder() {
    return (std::filesystem::temp_directory_path() / ("penumbra_refcache_" + std::to_string(::getpid()))).string();
}

TEST(ReferenceCacheTest, KeyCoversWhatDecidesThePixelsAndNothingElse) {
    const ReferenceScene scene = smallScene();
    const PathTracerOptions o = smallOptions();
    const uint64_t base = ReferenceCache::key(scene, o, 0);
    EXPECT_EQ(ReferenceCache::key(scene, o, 0), base);
    PathTracerOptions other = o;
    other.threads = 1;
    other.tileSize = 3;
    EXPECT_EQ(ReferenceCache::key(scene, other, 0), base);
    other = o;
    other.samplesPerPixel = 5;
    EXPECT_NE(ReferenceCache::key(scene, other, 0), base);
    other = o;
    other.width = 17;
    EXPECT_NE(ReferenceCache::key(scene, other, 0), base);
    EXPECT_NE(ReferenceCache::key(scene, o, 1), base);
    ReferenceScene moved = scene;
    moved.spheres[0].centre.x += 1e-3f;
    EXPECT_NE(ReferenceCache::key(moved, o, 0), base);
    ReferenceScene camera = scene;
    analytic::setCamera(camera, {0.0f, 2.0f, 5.01f}, {0.0f, 0.5f, 0.0f}, 50.0f, 1.0f);
    EXPECT_NE(ReferenceCache::key(camera, o, 0), base);
    ReferenceScene sun = scene;
    sun.sun.angularDiameterDeg = 1.0f;
    EXPECT_NE(ReferenceCache::key(sun, o, 0), base);
}

TEST(ReferenceCacheTest, TracesOnceThenLoadsTheSameImage) {
    const std::string folder = scratchFolder();
    const ReferenceCache cache(folder);
    const ReferenceScene scene = smallScene();
    const PathTracerOptions o = smallOptions();
    bool fromCache = true;
    const Result<PathTracedImage> first = cache.trace(scene, o, 0, &fromCache);
    ASSERT_TRUE(first) << first.error().message;
    EXPECT_FALSE(fromCache);
    const Result<PathTracedImage> second = cache.trace(scene, o, 0, &fromCache);
    ASSERT_TRUE(second) << second.error().message;
    EXPECT_TRUE(fromCache);
    EXPECT_EQ(first->mean.rgba, second->mean.rgba);
    EXPECT_EQ(first->standardError.rgba, second->standardError.rgba);
    EXPECT_EQ(first->rays, second->rays);

    // A truncated entry is not one.
    const std::string path = cache.pathOf(ReferenceCache::key(scene, o, 0));
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
    EXPECT_FALSE(cache.load(ReferenceCache::key(scene, o, 0)));
    EXPECT_FALSE(cache.load(12345));
    std::filesystem::remove_all(folder);
}

TEST(ReferenceCacheTest, StoreReportsPathAndReason) {
    const ReferenceCache cache("/proc/penumbra_no_such_folder");
    PathTracedImage empty;
    const Status s = cache.store(7, empty);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("/proc/penumbra_no_such_folder"), std::string::npos);
}

} // namespace
} // namespace penumbra
