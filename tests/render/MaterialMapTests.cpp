// SPDX-License-Identifier: MIT
// A material's maps (normal, metal-roughness, emissive, alpha mask) against what they must do,
// worked out on the CPU from the texels: the tilted normal's Lambert term, the factors' own
// Blinn-Phong terms, the emitted colour, and a cut-out that shows the ground and lets the sun
// through. Each is checked in every lighting pipeline (deferred stores the mapped surface in
// its G-buffer, or shades masked and emissive materials forward).
#include "penumbra/hierarchy/Primitives.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <cmath>
#include <string>

namespace penumbra {
namespace {

constexpr uint32_t kSize = 96;
constexpr LightPipeline kPipelines[] = {LightPipeline::Forward, LightPipeline::ForwardPlus, LightPipeline::Deferred,
                                        LightPipeline::Clustered};

Image8 solid(uint32_t width, uint32_t height, glm::u8vec4 texel) {
    Image8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = texel[int(i % 4)];
    return image;
}

class MaterialMaps : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(kSize, kSize);
        mSettings.sky.enabled = false;
        // The expectations below are Lambert and Blinn-Phong terms; the metal-roughness test also
        // runs the default model.
        mSettings.material.model = int(ShadingModel::BlinnPhong);
        mSettings.sky.model = int(SkyModel::Gradient); // the sun unfiltered by an atmosphere
        mSettings.sun.ambientIntensity = 0.0f;
        mSettings.sun.intensity = 1.0f;
        mSettings.sun.color = glm::vec3(1.0f);
        mSettings.sun.elevationDeg = 50.0f;
        mSettings.sun.azimuthDeg = 90.0f; // toward +X
        mSun = addSun(sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
        mCamera = addCamera({0.0f, 7.0f, 0.5f}, {0.0f, 0.0f, 0.0f}, 50.0f);
    }

    TextureHandle texture(const Image8& image, bool srgb) {
        auto t = mRender->createTexture(image, srgb, "test.map");
        EXPECT_TRUE(t.ok()) << t.error().message;
        return t.ok() ? *t : TextureHandle{};
    }
    MaterialHandle create(const MaterialDesc& d) {
        auto m = mRender->createMaterial(d);
        EXPECT_TRUE(m.ok()) << m.error().message;
        return m.ok() ? *m : MaterialHandle{};
    }
    Entity plane(MaterialHandle material, float size, glm::vec3 position) {
        auto mesh = mRender->createMesh(makePlane(size, size), "plane");
        EXPECT_TRUE(mesh.ok());
        return addObject(*mesh, material, position);
    }
    // The HDR target rendered with `pipeline`.
    ImageF render(LightPipeline pipeline) {
        mSettings.lighting.pipeline = int(pipeline);
        mView = renderOnce(mCamera, mSettings, {.hdr = true});
        return mRender->capturedHdr();
    }
    // The pixel of `hdr` that world point p projects to.
    glm::vec3 at(const ImageF& hdr, glm::vec3 p) const {
        const glm::vec4 clip = mView.proj * mView.view * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const auto x = uint32_t((ndc.x * 0.5f + 0.5f) * kSize), y = uint32_t((ndc.y * 0.5f + 0.5f) * kSize);
        return glm::vec3(hdr.at(std::min(x, kSize - 1), std::min(y, kSize - 1)));
    }
    // Over the colour channels (the alpha of what the pipelines write differs).
    static float largestDifference(const ImageF& a, const ImageF& b) {
        float worst = 0.0f;
        for (size_t i = 0; i < a.rgba.size(); ++i)
            if (i % 4 != 3) worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
        return worst;
    }
    static void expectNear(glm::vec3 got, glm::vec3 want, float tolerance, const std::string& what) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << what << " channel " << c;
    }

    RenderSettings mSettings;
    SceneView mView;
    Entity mSun, mCamera;
};

// A constant tangent-space normal tilted toward +X (the plane's tangent) turns the shading normal
// toward the sun: the pixel's radiance is albedo * N.L for that normal, N.L of the flat plane
// when normalScale is 0.
TEST_F(MaterialMaps, NormalMapTiltsTheShadingNormal) {
    mSettings.shadow.enabled = false;
    const glm::u8vec4 texel{200, 128, 230, 255};
    MaterialDesc d;
    d.baseColor = {0.6f, 0.6f, 0.6f, 1.0f};
    d.specularStrength = 0.0f;
    d.normalTexture = texture(solid(4, 4, texel), false);
    const glm::vec3 l = sunDirection(mSettings.sun);
    for (float scale : {1.0f, 0.5f, 0.0f}) {
        d.normalScale = scale;
        const Entity e = plane(create(d), 6.0f, {0, 0, 0});
        const glm::vec3 m = glm::vec3(texel) / 255.0f * 2.0f - 1.0f;
        // Tangent +X, normal +Y; the bitangent cross(n, t) = -Z is the image's up (-v).
        const glm::vec3 n = glm::normalize(glm::vec3(m.x * scale, m.z, -m.y * scale));
        if (scale == 1.0f) {
            EXPECT_GT(glm::dot(n, l), l.y + 0.05f) << "the tilt must brighten the plane";
        }
        const glm::vec3 want = glm::vec3(d.baseColor) * std::max(glm::dot(n, l), 0.0f);
        for (LightPipeline p : kPipelines)
            expectNear(at(render(p), {0.5f, 0.0f, 0.5f}), want, 2e-3f,
                       "scale " + std::to_string(scale) + " " + lightPipelineName(p));
        mScene.destroyEntity(e);
    }
}

// Per-pixel metal-roughness from a texture gives the image of constants set from the same
// values; another texel gives another image.
TEST_F(MaterialMaps, MetalRoughnessMapGivesTheTermsOfItsTexel) {
    mSettings.shadow.enabled = false;
    auto sphere = mRender->createMesh(makeUvSphere(1.5f, 48, 24), "sphere");
    ASSERT_TRUE(sphere.ok());
    const glm::u8vec4 texel{0, 90, 200, 255}; // G roughness, B metalness
    MaterialDesc mapped;
    mapped.baseColor = {0.5f, 0.3f, 0.2f, 1.0f};
    mapped.metalRoughnessTexture = texture(solid(2, 2, texel), false);
    mapped.metallic = 1.0f;
    mapped.roughness = 0.8f;
    MaterialDesc constant = mapped;
    constant.metalRoughnessTexture = {};
    constant.metallic = texel.b / 255.0f;
    constant.roughness = 0.8f * texel.g / 255.0f;
    const BlinnPhongTerms terms = blinnPhongFromMetalRoughness(constant.metallic, constant.roughness);
    constant.specularStrength = terms.specularStrength;
    constant.shininess = terms.shininess;
    MaterialDesc rougher = mapped;
    rougher.metalRoughnessTexture = texture(solid(2, 2, {0, 250, 200, 255}), false);
    const MaterialHandle materials[] = {create(constant), create(mapped), create(rougher)};
    for (ShadingModel model : {ShadingModel::BlinnPhong, ShadingModel::Pbr}) {
        SCOPED_TRACE(model == ShadingModel::Pbr ? "pbr" : "blinnphong");
        mSettings.material.model = int(model);
        Entity e = addObject(*sphere, materials[0], {0, 0, 0});
        const ImageF want = render(LightPipeline::Forward);
        mScene.destroyEntity(e);
        e = addObject(*sphere, materials[1], {0, 0, 0});
        for (LightPipeline p : kPipelines) {
            // The G-buffer keeps PBR roughness in 8 bits.
            const float tolerance = model == ShadingModel::Pbr && p == LightPipeline::Deferred ? 2e-2f : 2e-3f;
            EXPECT_LT(largestDifference(render(p), want), tolerance) << lightPipelineName(p);
        }
        mScene.destroyEntity(e);
        e = addObject(*sphere, materials[2], {0, 0, 0});
        EXPECT_GT(largestDifference(render(LightPipeline::Forward), want), 0.05f) << "the texel must matter";
        mScene.destroyEntity(e);
    }
}

// Emission = emissiveColor * the sRGB-decoded emissive texel, on a black surface without light.
TEST_F(MaterialMaps, EmissiveMapScalesTheEmittedColour) {
    mSettings.sun.intensity = 0.0f;
    mScene.get<Light>(mSun)->intensity = 0.0f;
    const glm::u8vec4 texel{255, 128, 30, 255};
    MaterialDesc d;
    d.baseColor = {0.0f, 0.0f, 0.0f, 1.0f};
    d.emissiveColor = {2.0f, 1.0f, 4.0f};
    d.emissiveTexture = texture(solid(2, 2, texel), true);
    plane(create(d), 6.0f, {0, 0, 0});
    const glm::vec3 want = d.emissiveColor * glm::vec3(srgbToLinear(texel.r / 255.0f), srgbToLinear(texel.g / 255.0f),
                                                       srgbToLinear(texel.b / 255.0f));
    for (LightPipeline p : kPipelines)
        expectNear(at(render(p), {0.5f, 0.0f, 0.5f}), want, want.b * 0.01f + 1e-3f, lightPipelineName(p));
}

// A masked quad over a lit ground, opaque only where u > 0.5 (x > 0). The sun (toward +X, 50
// degrees up) throws the opaque half's shadow onto the ground at x - cot(50)..0 and would throw
// the cut half's beyond it, where the ground must stay lit.
TEST_F(MaterialMaps, AlphaMaskCutsTheSurfaceAndItsShadow) {
    MaterialDesc ground;
    ground.baseColor = {0.5f, 0.5f, 0.5f, 1.0f};
    ground.specularStrength = 0.0f;
    plane(create(ground), 12.0f, {0, 0, 0});
    Image8 mask = solid(4, 1, {255, 255, 255, 255});
    mask.pixel(0, 0)[3] = mask.pixel(1, 0)[3] = 0;
    MaterialDesc cut;
    cut.baseColor = {0.8f, 0.1f, 0.1f, 1.0f};
    cut.specularStrength = 0.0f;
    cut.blend = BlendMode::Mask;
    cut.cull = CullMode::None;
    cut.albedoTexture = texture(mask, true);
    plane(create(cut), 2.0f, {0, 1, 0});
    const glm::vec3 l = sunDirection(mSettings.sun);
    const float run = l.x / l.y; // x offset from the quad's height down to the ground's shadow
    const glm::vec3 lit = glm::vec3(ground.baseColor) * l.y;
    for (LightPipeline p : kPipelines) {
        const std::string name = lightPipelineName(p);
        const ImageF hdr = render(p);
        // The opaque half: the quad's colour, lit from above.
        expectNear(at(hdr, {0.6f, 1.0f, 0.0f}), glm::vec3(cut.baseColor) * l.y, 0.02f, name + " opaque half");
        // Seen through the cut half: the ground, in the opaque half's shadow.
        const glm::vec3 under = at(hdr, {0.35f - run, 0.0f, 0.0f});
        EXPECT_LT(under.r, lit.r * 0.2f) << name << ": the opaque half casts no shadow";
        EXPECT_NEAR(under.g, under.r, 1e-3f) << name << ": the cut half is drawn";
        // Where only the cut half could shadow it: lit ground.
        expectNear(at(hdr, {-0.6f - run, 0.0f, 0.0f}), lit, 0.02f, name + " behind the cut half");
    }
}

} // namespace
} // namespace penumbra
