// SPDX-License-Identifier: MIT
// Instanced draws change how the scene is submitted, not what it looks like: a scene of
// interleaved meshes and materials (opaque, two-sided, blended) rendered with render.instancing
// on equals the one-draw-per-entity image pixel for pixel in the forward and deferred pipelines
// (the shadow map re-rendered each time), with far fewer draw calls.
#include "penumbra/hierarchy/Primitives.h"
#include "support/HeadlessFixture.h"

namespace penumbra {
namespace {

class Instancing : public HeadlessRenderTest {};

size_t differingBytes(const Image8& a, const Image8& b) {
    if (a.rgba.size() != b.rgba.size()) return a.rgba.size() + b.rgba.size();
    size_t n = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) n += a.rgba[i] != b.rgba[i];
    return n;
}

TEST_F(Instancing, TheInstancedImageEqualsOneDrawPerEntity) {
    createRender(160, 90);
    auto cube = mRender->createMesh(makeCube(1.0f), "cube");
    auto sphere = mRender->createMesh(makeUvSphere(0.5f, 16, 8), "sphere");
    auto plane = mRender->createMesh(makePlane(40.0f, 40.0f, 1), "ground");
    ASSERT_TRUE(cube.ok() && sphere.ok() && plane.ok());
    const MaterialHandle grey = material({0.6f, 0.6f, 0.6f}, 0.3f, 32.0f);
    const MaterialHandle red = material({0.8f, 0.2f, 0.1f}, 0.5f, 64.0f);
    MaterialDesc twoSided;
    twoSided.name = "two-sided";
    twoSided.cull = CullMode::None;
    twoSided.baseColor = {0.2f, 0.5f, 0.9f, 1.0f};
    MaterialDesc glass;
    glass.name = "glass";
    glass.blend = BlendMode::Alpha;
    glass.baseColor = {0.3f, 0.9f, 0.4f, 0.5f};
    auto blue = mRender->createMaterial(twoSided);
    auto green = mRender->createMaterial(glass);
    ASSERT_TRUE(blue.ok() && green.ok());
    addObject(*plane, grey, {0, 0, 0});
    // Meshes and materials alternate in entity order, so batches gather items from all over the
    // list; objects overlap and shadow each other.
    const MaterialHandle materials[4] = {grey, red, *blue, *green};
    int cubes = 0, spheres = 0;
    for (int i = -6; i <= 6; ++i)
        for (int j = -6; j <= 6; ++j) {
            // Blended ones are all spheres: their back-to-front runs merge too.
            const bool isCube = (i + j) % 2 != 0;
            addObject(isCube ? *cube : *sphere, materials[isCube ? cubes++ % 3 : spheres++ % 4],
                      {0.9f * i, 0.5f + 0.1f * (j % 3), 0.9f * j}, glm::vec3(0.7f + 0.04f * float((i + 6) % 5)));
        }
    const Entity camera = addCamera({0.0f, 5.0f, 9.0f}, {0.0f, 0.0f, 0.0f}, 60.0f);
    addSun({0.3f, 0.8f, 0.4f}, glm::vec3(1.0f), 1.0f);

    for (LightPipeline pipeline : {LightPipeline::Forward, LightPipeline::Deferred}) {
        SCOPED_TRACE(lightPipelineName(pipeline));
        RenderSettings settings;
        settings.lighting.pipeline = int(pipeline);
        settings.shadow.cacheStatic = false;
        settings.instancing = false;
        renderOnce(camera, settings, {.display = true});
        const Image8 single = mRender->capturedDisplay();
        const RenderStats one = mRender->stats();
        settings.instancing = true;
        renderOnce(camera, settings, {.display = true});
        const Image8 instanced = mRender->capturedDisplay();
        const RenderStats many = mRender->stats();
        EXPECT_EQ(differingBytes(single, instanced), 0u) << "instancing changed the image";
        for (PassId p : {PassId::Shadow, pipeline == LightPipeline::Deferred ? PassId::Prepass : PassId::Scene}) {
            const PassDraws& a = one.passDraws[size_t(p)];
            const PassDraws& b = many.passDraws[size_t(p)];
            EXPECT_EQ(a.items, b.items) << passName(p);
            EXPECT_EQ(a.calls, a.items) << passName(p) << ": one draw per entity";
            EXPECT_GT(a.items, 40u) << passName(p);
            EXPECT_LE(b.calls, 8u) << passName(p) << ": the ground, 2 meshes x 3 opaque materials, the blended spheres";
        }
    }
}

} // namespace
} // namespace penumbra
