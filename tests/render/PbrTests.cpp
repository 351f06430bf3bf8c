// SPDX-License-Identifier: MIT
// The physically based material model on the GPU against references that are not the shaders:
// the metallic-roughness BRDF evaluated on the CPU (reference/MetallicRoughness, deterministic
// quadrature of its own) at analytically ray-cast sphere points, and the white furnace, whose
// answer is known: a white metal under a uniform white environment reflects exactly what it
// receives.
#include "penumbra/hierarchy/Primitives.h"
#include "reference/MetallicRoughness.h"
#include "render/DfgLut.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <cmath>
#include <vector>

namespace penumbra {
namespace {

RenderSettings pbrSettings() {
    RenderSettings s;
    s.material.model = int(ShadingModel::Pbr);
    s.sky.model = int(SkyModel::Gradient); // the sun unfiltered by an atmosphere (AtmosphereTests.cpp)
    s.ibl.enabled = false;                 // the constant ambient: a uniform environment
    s.sky.enabled = false;
    s.shadow.enabled = false;
    s.sun.ambientColor = {0.4f, 0.5f, 0.6f};
    s.sun.ambientIntensity = 0.25f;
    return s;
}

class PbrSphere : public HeadlessRenderTest {
protected:
    MaterialHandle pbrMaterial(glm::vec3 base, float metallic, float roughness) {
        MaterialDesc d;
        d.baseColor = glm::vec4(base, 1.0f);
        d.metallic = metallic;
        d.roughness = roughness;
        auto m = mRender->createMaterial(d);
        EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
        return m.ok() ? *m : MaterialHandle{};
    }

    struct Pixel {
        glm::vec3 gpu;
        glm::vec3 normal;
        glm::vec3 toViewer;
    };
    // HDR pixels of the unit sphere at the origin, away from its silhouette.
    std::vector<Pixel> spherePixels(const SceneView& view, float minFacing = 0.35f) const {
        const ImageF& hdr = mRender->capturedHdr();
        const glm::mat4 inv = glm::inverse(view.proj * view.view);
        std::vector<Pixel> out;
        for (uint32_t y = 0; y < mHeight; ++y)
            for (uint32_t x = 0; x < mWidth; ++x) {
                const Ray ray = cameraRay(inv, x, y, mWidth, mHeight);
                const auto t = intersectSphere(ray, glm::vec3(0.0f), 1.0f);
                if (!t) continue;
                const glm::vec3 n = glm::normalize(ray.origin + *t * ray.direction);
                if (glm::dot(n, -ray.direction) < minFacing) continue;
                out.push_back({glm::vec3(hdr.at(x, y)), n, -ray.direction});
            }
        return out;
    }
};

struct Case {
    glm::vec3 base;
    float metallic;
    float roughness;
};

TEST_F(PbrSphere, LitSpherePixelsEqualTheMetallicRoughnessBrdfOnTheCpu) {
    createRender(160, 120);
    auto mesh = mRender->createMesh(makeUvSphere(1.0f, 128, 64), "sphere");
    ASSERT_TRUE(mesh.ok());
    const glm::vec3 toSun = glm::normalize(glm::vec3(0.5f, 0.8f, 0.3f));
    const glm::vec3 sunColor{1.0f, 0.95f, 0.9f};
    const float sunIntensity = 1.5f;
    const RenderSettings settings = pbrSettings();
    const glm::vec3 ambient = settings.sun.ambientColor * settings.sun.ambientIntensity;
    const Case cases[] = {{{0.8f, 0.3f, 0.2f}, 0.0f, 0.5f},
                          {{0.9f, 0.7f, 0.3f}, 1.0f, 0.3f},
                          {{0.6f, 0.6f, 0.6f}, 1.0f, 0.9f},
                          {{0.2f, 0.4f, 0.8f}, 0.0f, 0.15f}};
    for (const Case& c : cases) {
        SCOPED_TRACE("metallic " + std::to_string(c.metallic) + " roughness " + std::to_string(c.roughness));
        const MaterialHandle material = pbrMaterial(c.base, c.metallic, c.roughness);
        const Entity entities[] = {addObject(*mesh, material, glm::vec3(0.0f)), addSun(toSun, sunColor, sunIntensity),
                                   addCamera({0.0f, 0.5f, 4.0f}, {0, 0, 0}, 40.0f)};
        const Entity cam = entities[2];
        const SceneView view = renderOnce(cam, settings, {.hdr = true});
        const MetallicRoughnessLobe lobe({.albedo = c.base, .model = MaterialModel::MetallicRoughness,
                                          .metallic = c.metallic, .roughness = c.roughness},
                                         true);
        uint64_t tested = 0, ok = 0;
        double worst = 0.0;
        for (const Pixel& p : spherePixels(view)) {
            const glm::vec3 expected = ambient * lobe.ambient(p.normal, p.toViewer) +
                                       sunColor * sunIntensity * lobe.direct(p.normal, toSun, p.toViewer);
            const glm::vec3 d = glm::abs(p.gpu - expected);
            const glm::vec3 tol = glm::vec3(0.01f) + 0.03f * expected;
            tested++;
            if (d.x <= tol.x && d.y <= tol.y && d.z <= tol.z) ok++;
            worst = std::max(worst, double(glm::max(d.x, glm::max(d.y, d.z))));
        }
        ASSERT_GT(tested, 2000u);
        EXPECT_GE(double(ok) / double(tested), 0.99) << ok << " of " << tested << " pixels match; worst " << worst;
        for (Entity e : entities) mScene.destroyEntity(e);
        mRender->destroy(material);
    }
}

// The per-term debug views at the pixel whose normal faces the camera and the sun behind it
// (n = l = v = h): F = f0, G2 = 1, D = 1 / (pi alpha^2), all from the definitions.
TEST_F(PbrSphere, BrdfTermViewsShowEachTermOfTheDefinition) {
    createRender(96, 96);
    auto mesh = mRender->createMesh(makeUvSphere(1.0f, 128, 64), "sphere");
    ASSERT_TRUE(mesh.ok());
    RenderSettings settings = pbrSettings();
    settings.shadow.enabled = false;
    const glm::vec3 eye{0.0f, 0.0f, 4.0f};
    struct Term {
        glm::vec3 base;
        float metallic, roughness;
        glm::vec3 f0;
    };
    for (const Term& c : {Term{{0.8f, 0.3f, 0.2f}, 0.0f, 0.5f, glm::vec3(0.04f)},
                          Term{{0.9f, 0.6f, 0.2f}, 1.0f, 0.3f, {0.9f, 0.6f, 0.2f}}}) {
        const MaterialHandle material = pbrMaterial(c.base, c.metallic, c.roughness);
        const Entity entities[] = {addObject(*mesh, material, glm::vec3(0.0f)),
                                   addSun(glm::normalize(eye), glm::vec3(1.0f), 1.0f), addCamera(eye, {0, 0, 0}, 40.0f)};
        auto centre = [&](DebugView view) {
            settings.debugView = int(view);
            renderOnce(entities[2], settings, {.hdr = true});
            return glm::vec3(mRender->capturedHdr().at(48, 48));
        };
        const glm::vec3 f = centre(DebugView::BrdfFresnel);
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(f[ch], c.f0[ch], 0.01f) << "F channel " << ch;
        EXPECT_NEAR(centre(DebugView::BrdfGeometry).r, 1.0f, 0.02f);
        const float alpha = c.roughness * c.roughness, d = 1.0f / (3.14159265f * alpha * alpha);
        EXPECT_NEAR(centre(DebugView::BrdfDistribution).r, d / (1.0f + d), 0.01f);
        EXPECT_GT(centre(DebugView::BrdfSpecular).r, 0.0f);
        if (c.metallic == 1.0f) {
            EXPECT_EQ(centre(DebugView::BrdfDiffuse), glm::vec3(0.0f)) << "metals have no diffuse";
        }
        for (Entity e : entities) mScene.destroyEntity(e);
        mRender->destroy(material);
    }
}

// Mean HDR value of a white metal sphere of this roughness under a uniform white environment.
struct FurnaceResult {
    double mean = 0.0, min = 1e9, max = 0.0, expectedMean = 0.0;
};

class Furnace : public PbrSphere {
protected:
    FurnaceResult measure(float roughness, bool compensate, MeshHandle mesh) {
        const MaterialHandle material = pbrMaterial(glm::vec3(1.0f), 1.0f, roughness);
        const Entity entities[] = {addObject(mesh, material, glm::vec3(0.0f)),
                                   addSun(glm::vec3(0, 1, 0), glm::vec3(1.0f), 0.0f), // no direct light
                                   addCamera({0.0f, 0.0f, 4.0f}, {0, 0, 0}, 40.0f)};
        const Entity cam = entities[2];
        RenderSettings s = pbrSettings();
        s.sun.ambientColor = glm::vec3(1.0f);
        s.sun.ambientIntensity = 1.0f;
        s.material.energyCompensation = compensate;
        const SceneView view = renderOnce(cam, s, {.hdr = true});
        const MetallicRoughnessLobe lobe({.albedo = glm::vec3(1.0f), .model = MaterialModel::MetallicRoughness,
                                          .metallic = 1.0f, .roughness = roughness},
                                         compensate);
        FurnaceResult r;
        size_t count = 0;
        for (const Pixel& p : spherePixels(view, 0.1f)) {
            const double v = (p.gpu.r + p.gpu.g + p.gpu.b) / 3.0;
            r.mean += v;
            r.min = std::min(r.min, v);
            r.max = std::max(r.max, v);
            r.expectedMean += lobe.ambient(p.normal, p.toViewer).r;
            count++;
        }
        EXPECT_GT(count, 1000u);
        r.mean /= double(std::max<size_t>(count, 1));
        r.expectedMean /= double(std::max<size_t>(count, 1));
        for (Entity e : entities) mScene.destroyEntity(e);
        mRender->destroy(material);
        return r;
    }
};

TEST_F(Furnace, WhiteMetalReflectsWhatItReceivesWithCompensationAndLosesTheCpuIntegralWithout) {
    createRender(128, 128);
    auto mesh = mRender->createMesh(makeUvSphere(1.0f, 128, 64), "sphere");
    ASSERT_TRUE(mesh.ok());
    for (float roughness : {0.1f, 0.5f, 1.0f}) {
        SCOPED_TRACE("roughness " + std::to_string(roughness));
        const FurnaceResult on = measure(roughness, true, *mesh);
        EXPECT_NEAR(on.min, 1.0, 0.02);
        EXPECT_NEAR(on.max, 1.0, 0.02);
        // Without compensation the lobe loses what the CPU quadrature says it loses.
        const FurnaceResult off = measure(roughness, false, *mesh);
        EXPECT_NEAR(off.mean, off.expectedMean, 0.01);
        if (roughness >= 0.5f) {
            EXPECT_LT(off.mean, 0.97);
        }
        EXPECT_LE(off.max, 1.0 + 1e-3);
    }
}

// The engine's split-sum LUT (visible normals sampled over a Hammersley set) against the
// reference's own dense quadrature over D at the texels.
TEST(DfgLut, MatchesTheReferenceQuadratureOfTheSpecularLobe) {
    const DfgLut lut = computeDfgLut();
    double worstGrazing = 0.0, worst = 0.0;
    for (int j = 1; j < lut.size; j += 5) {
        const float roughness = float(j) / float(lut.size - 1);
        const float alpha = std::max(roughness, 0.045f) * std::max(roughness, 0.045f);
        for (int i : {0, 1, 3, 8, 16, 31}) {
            const float nv = std::max(float(i) / float(lut.size - 1), 1e-4f);
            const glm::vec2 ab = lut.texels[size_t(j) * size_t(lut.size) + size_t(i)];
            // The horizon's edge in the reference's integrand needs a finer grid at grazing views.
            const int steps = nv < 0.1f ? 2048 : 512;
            const glm::dvec2 e = MetallicRoughnessLobe::specularIntegrals(nv, alpha, steps, steps / 2);
            // A + B is the lobe's albedo with F = 1, B its (1 - V.H)^5-weighted part.
            const double d = std::max(std::abs(ab.x + ab.y - e.x), std::abs(ab.y - e.y));
            (nv < 0.1f ? worstGrazing : worst) = std::max(nv < 0.1f ? worstGrazing : worst, d);
        }
    }
    EXPECT_LT(worst, 0.005);
    EXPECT_LT(worstGrazing, 0.01);
}

} // namespace
} // namespace penumbra
