// SPDX-License-Identifier: MIT
#include "app/DemoScenes.h"
#include "penumbra/hierarchy/Primitives.h"
#include "support/HeadlessFixture.h"

#include <cmath>
#include <limits>

namespace penumbra {
namespace {

class RenderResources : public HeadlessRenderTest {};

TEST_F(RenderResources, StaleMeshHandleIsRejectedAfterDestroyAndReuse) {
    createRender(32, 32);
    auto a = mRender->createMesh(makeCube(1.0f), "a");
    ASSERT_TRUE(a.ok());
    glm::vec3 lo, hi;
    EXPECT_TRUE(mRender->meshBounds(*a, lo, hi));
    mRender->destroy(*a);
    EXPECT_FALSE(mRender->meshBounds(*a, lo, hi));
    auto b = mRender->createMesh(makeCube(2.0f), "b"); // reuses the slot
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(a->index(), b->index());
    EXPECT_NE(*a, *b);
    EXPECT_FALSE(mRender->meshBounds(*a, lo, hi));
    EXPECT_TRUE(mRender->meshBounds(*b, lo, hi));
    EXPECT_FLOAT_EQ(hi.x, 1.0f);
    mRender->destroy(*a); // destroying a stale handle is a no-op
    EXPECT_TRUE(mRender->meshBounds(*b, lo, hi));
}

TEST_F(RenderResources, BadMeshDataIsReportedNotUploaded) {
    createRender(32, 32);
    MeshData bad = makeCube(1.0f);
    bad.indices[5] = 100000;
    auto r = mRender->createMesh(bad, "outOfRange");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("out of range"), std::string::npos) << r.error().message;
    MeshData nan = makeCube(1.0f);
    nan.vertices[3].position.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(mRender->createMesh(nan, "nan").ok());
    EXPECT_FALSE(mRender->createMesh(MeshData{}, "empty").ok());
    EXPECT_EQ(mRender->liveResourceCount(), 0u);
}

TEST_F(RenderResources, MaterialWithStaleTextureIsAnError) {
    createRender(32, 32);
    Image8 img{2, 2, std::vector<uint8_t>(16, 200)};
    auto tex = mRender->createTexture(img, true, "t");
    ASSERT_TRUE(tex.ok());
    mRender->destroy(*tex);
    MaterialDesc d;
    d.albedoTexture = *tex;
    EXPECT_FALSE(mRender->createMaterial(d).ok());
}

TEST_F(RenderResources, CreatingAndDestroyingDuringAndBetweenFramesIsSafe) {
    createRender(64, 48);
    addSun({0.3f, 0.8f, 0.2f}, glm::vec3(1.0f), 1.5f);
    Entity cam = addCamera({0, 3, 6}, {0, 0, 0});
    const size_t baseline = mRender->liveResourceCount();
    Entity previous;
    MeshHandle prevMesh;
    MaterialHandle prevMat;
    TextureHandle prevTex;
    for (int i = 0; i < 12; ++i) {
        auto mesh = mRender->createMesh(makeUvSphere(0.5f + 0.05f * float(i), 16, 8), "s");
        Image8 img{4, 4, std::vector<uint8_t>(64, uint8_t(20 * i))};
        auto tex = mRender->createTexture(img, true, "t");
        ASSERT_TRUE(mesh.ok() && tex.ok());
        MaterialDesc d;
        d.albedoTexture = *tex;
        auto mat = mRender->createMaterial(d);
        ASSERT_TRUE(mat.ok());
        Entity e = addObject(*mesh, *mat, {0, 0, 0});
        if (previous) {
            // Destroy what the previous frame (possibly still in flight) used.
            mScene.destroyEntity(previous);
            mRender->destroy(prevMat);
            mRender->destroy(prevTex);
            mRender->destroy(prevMesh);
        }
        previous = e;
        prevMesh = *mesh;
        prevMat = *mat;
        prevTex = *tex;
        renderOnce(cam, RenderSettings{}, {});
    }
    mScene.destroyEntity(previous);
    mRender->destroy(prevMat);
    mRender->destroy(prevTex);
    mRender->destroy(prevMesh);
    renderOnce(cam, RenderSettings{}, {});
    EXPECT_EQ(mRender->liveResourceCount(), baseline);
}

TEST_F(RenderResources, ShadowResolutionAndTargetSizeChangeMidRun) {
    createRender(80, 60);
    auto built = buildDemoScene("default", mScene, *mRender);
    ASSERT_TRUE(built.ok());
    aimSun(mScene, built->sun, {0.4f, 0.7f, -0.3f}, glm::vec3(1.0f), 1.5f);
    RenderSettings s;
    for (int res : {512, 1024, 256}) {
        s.shadow.resolution = res;
        renderOnce(built->camera, s, {});
    }
    mRender->resizeHeadless(120, 40);
    mWidth = 120;
    mHeight = 40;
    renderOnce(built->camera, s, {.display = true, .hdr = true});
    EXPECT_EQ(mRender->capturedDisplay().width, 120u);
    EXPECT_EQ(mRender->capturedDisplay().height, 40u);
    EXPECT_EQ(mRender->capturedHdr().width, 120u);
    releaseScene(*built, mScene, *mRender);
}

TEST_F(RenderResources, BuffersTexturesAndSamplersOfEveryKind) {
    createRender(32, 32);
    const size_t baseline = mRender->liveResourceCount();
    std::vector<float> data(256, 1.5f);
    for (BufferUsage u : {BufferUsage::Vertex, BufferUsage::Index, BufferUsage::Uniform, BufferUsage::Storage,
                          BufferUsage::Staging}) {
        for (bool host : {false, true}) {
            auto b = mRender->createBuffer({.usage = u, .size = data.size() * 4, .hostVisible = host}, data.data());
            ASSERT_TRUE(b.ok()) << b.error().message;
            EXPECT_TRUE(mRender->updateBuffer(*b, data.data(), 64, 128).ok());
            EXPECT_FALSE(mRender->updateBuffer(*b, data.data(), 64, data.size() * 4 - 8).ok()) << "range past the end";
            mRender->destroy(*b);
            EXPECT_FALSE(mRender->updateBuffer(*b, data.data(), 4, 0).ok()) << "stale handle";
        }
    }
    EXPECT_FALSE(mRender->createBuffer({.size = 0}).ok());

    std::vector<uint8_t> cube(6 * 8 * 8 * 4, 128);
    auto c = mRender->createTexture({.width = 8, .height = 8, .format = TextureFormat::Rgba8Srgb, .cube = true},
                                    cube.data(), cube.size());
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_FALSE(mRender->createTexture({.width = 8, .height = 8, .cube = true}, cube.data(), cube.size() - 4).ok());
    EXPECT_FALSE(mRender->createTexture({.width = 8, .height = 4, .cube = true}, nullptr, 0).ok());
    auto colour = mRender->createTexture({.width = 64, .height = 32, .format = TextureFormat::Rgba16Float,
                                          .colorAttachment = true}, nullptr, 0);
    auto depth = mRender->createTexture({.width = 64, .height = 32, .format = TextureFormat::Depth32,
                                         .depthAttachment = true}, nullptr, 0);
    ASSERT_TRUE(colour.ok() && depth.ok());
    auto sampler = mRender->createSampler({.filter = SamplerFilter::Nearest, .address = SamplerAddress::ClampToEdge,
                                           .anisotropy = 8.0f});
    auto shadowSampler = mRender->createSampler({.depthCompare = true});
    ASSERT_TRUE(sampler.ok() && shadowSampler.ok());
    EXPECT_EQ(mRender->liveResourceCount(), baseline + 5);
    for (TextureHandle t : {*c, *colour, *depth}) mRender->destroy(t);
    mRender->destroy(*sampler);
    mRender->destroy(*shadowSampler);
    EXPECT_EQ(mRender->liveResourceCount(), baseline);
}

TEST_F(RenderResources, DefaultSceneFitsTheDeviceMemoryBudgetAt720p) {
    createRender(1280, 720);
    auto built = buildDemoScene("default", mScene, *mRender);
    ASSERT_TRUE(built.ok());
    renderOnce(built->camera, RenderSettings{}, {});
    const RenderStats s = mRender->stats();
    EXPECT_LE(s.deviceMemoryReserved, 128ull << 20) << "device memory budget for `default` is 128 MiB";
    EXPECT_GT(s.deviceMemoryUsed, 0u);
    releaseScene(*built, mScene, *mRender);
}

} // namespace
} // namespace penumbra
