// SPDX-License-Identifier: MIT
// The path tracer's (and ReferenceRenderer's) textured and alpha-tested/blended materials against closed forms: the
// expected values (texel decoding, bilinear weights, which texels are cut out, the tilted
// normal's cosine) are computed here from their definitions, not by the code under test.
#include "reference/PathTracer.h"

#include "reference/AnalyticScenes.h"
#include "reference/ReferenceRenderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace penumbra {
namespace {

constexpr uint32_t kThreads = 2;

// A quad in the plane y = height over [-1, 1]^2, facing +y, uv = (x + 1, z + 1) / 2 * uvScale,
// tangent +x (the direction of increasing u).
MeshData quad(float height, float uvScale) {
    MeshData m;
    const glm::vec2 corners[4] = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};
    for (glm::vec2 c : corners)
        m.vertices.push_back({.position = {c.x, height, c.y},
                              .normal = {0, 1, 0},
                              .uv = (c + 1.0f) * 0.5f * uvScale,
                              .tangent = {1, 0, 0, 1}});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.computeBounds();
    return m;
}

ReferenceMaterial diffuse(glm::vec3 albedo) {
    ReferenceMaterial m;
    m.albedo = albedo;
    m.specular = 0.0f;
    return m;
}

// Orthographic, straight down over [-1, 1]^2 (camera rays parallel to an overhead sun).
void setTopCamera(ReferenceScene& scene) {
    scene.view = glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0, 0, 0), glm::vec3(0, 0, -1));
    scene.proj = glm::orthoRH_ZO(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    scene.proj[1][1] *= -1.0f;
}

// Where the centre of pixel (x, y) meets the plane y = height (analytic).
glm::dvec3 pixelOnPlane(const ReferenceScene& scene, uint32_t x, uint32_t y, uint32_t w, uint32_t h, double height) {
    const analytic::Ray r = analytic::pixelRay(scene, x, y, w, h);
    const double t = (height - r.origin.y) / r.direction.y;
    return r.origin + t * r.direction;
}

std::unique_ptr<PathTracer> makeTracer(const ReferenceScene& scene) {
    auto tracer = PathTracer::create(scene, kThreads);
    EXPECT_TRUE(tracer) << (tracer ? std::string() : tracer.error().message);
    return tracer ? std::move(tracer.value()) : nullptr;
}

PathTracerOptions options(uint32_t w, uint32_t h, uint32_t spp, bool jitter) {
    PathTracerOptions o;
    o.width = w;
    o.height = h;
    o.samplesPerPixel = spp;
    o.threads = kThreads;
    o.jitter = jitter;
    return o;
}

std::shared_ptr<const ReferenceTexture> texture(uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba, bool srgb) {
    auto image = std::make_shared<Image8>(Image8{w, h, rgba});
    return std::make_shared<ReferenceTexture>(image, srgb);
}

double srgbDecode(uint8_t v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Bilinear with repeat over texel centres (i + 0.5) / size of channel `ch`, texels decoded first.
double bilinear(const std::vector<uint8_t>& rgba, uint32_t w, uint32_t h, glm::dvec2 uv, int ch, bool srgb) {
    const double x = uv.x * w - 0.5, y = uv.y * h - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    double sum = 0.0;
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
            const long xi = ((long(x0) + dx) % long(w) + long(w)) % long(w);
            const long yi = ((long(y0) + dy) % long(h) + long(h)) % long(h);
            const uint8_t v = rgba[(size_t(yi) * w + size_t(xi)) * 4 + size_t(ch)];
            const double weight = (dx ? x - x0 : 1.0 - (x - x0)) * (dy ? y - y0 : 1.0 - (y - y0));
            sum += weight * (srgb ? srgbDecode(v) : v / 255.0);
        }
    return sum;
}

// A 4 x 4 texture of distinct colours (a checker of bright and dark with a tint per texel).
std::vector<uint8_t> checkerTexels() {
    std::vector<uint8_t> rgba;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const bool bright = (x + y) % 2 == 0;
            rgba.insert(rgba.end(), {uint8_t(bright ? 230 : 40), uint8_t(bright ? 200 - 10 * x : 60 + 10 * y),
                                     uint8_t(bright ? 120 + 20 * y : 20), 255});
        }
    return rgba;
}

TEST(PathTracerMaterials, CheckerTexturedDiffusePlaneUnderUniformSkyIsTexelAlbedoTimesSky) {
    const std::vector<uint8_t> texels = checkerTexels();
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    const glm::vec3 sky(0.9f, 1.0f, 1.1f), factor(0.9f, 0.8f, 1.0f);
    ReferenceMaterial m = diffuse(factor);
    m.baseColorTexture = texture(4, 4, texels, true);
    scene.meshes.push_back({.mesh = quad(0.0f, 2.0f), .material = m}); // uv 0..2: the texture repeats
    setTopCamera(scene);
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    constexpr uint32_t kSize = 48;
    PathTracerOptions o = options(kSize, kSize, 1, false);
    o.sky = [sky](glm::vec3) { return sky; };
    const PathTracedImage image = tracer->render(o);
    // One sample a pixel is exact: the cosine-sampled bounce of a Lambertian plane always sees the sky.
    double worst = 0.0, contrast = 0.0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::dvec3 p = pixelOnPlane(scene, x, y, kSize, kSize, 0.0);
            const glm::dvec2 uv = (glm::dvec2(p.x, p.z) + 1.0) * 0.5 * 2.0;
            ASSERT_EQ(image.mean.at(x, y).a, 1.0f);
            for (int c = 0; c < 3; ++c) {
                const double want = factor[c] * bilinear(texels, 4, 4, uv, c, true) * sky[c];
                worst = std::max(worst, std::abs(image.mean.at(x, y)[c] - want) / want);
                contrast = std::max(contrast, want);
            }
        }
    std::printf("worst relative error %.3g (brightest expected %.3f)\n", worst, contrast);
    EXPECT_LT(worst, 3e-5);
}

TEST(PathTracerMaterials, EmissiveTextureTimesEmissiveColour) {
    const std::vector<uint8_t> texels = checkerTexels();
    ReferenceScene scene;
    scene.sun.intensity = 0.0f;
    ReferenceMaterial m = diffuse(glm::vec3(0.0f));
    m.emissiveColor = {2.0f, 1.0f, 0.5f};
    m.emissiveTexture = texture(4, 4, texels, true);
    scene.meshes.push_back({.mesh = quad(0.0f, 1.0f), .material = m});
    setTopCamera(scene);
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    constexpr uint32_t kSize = 32;
    const PathTracedImage image = tracer->render(options(kSize, kSize, 1, false));
    double worst = 0.0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::dvec3 p = pixelOnPlane(scene, x, y, kSize, kSize, 0.0);
            const glm::dvec2 uv = (glm::dvec2(p.x, p.z) + 1.0) * 0.5;
            for (int c = 0; c < 3; ++c) {
                const double want = m.emissiveColor[c] * bilinear(texels, 4, 4, uv, c, true);
                worst = std::max(worst, std::abs(image.mean.at(x, y)[c] - want) / want);
            }
        }
    EXPECT_LT(worst, 3e-5);
}

// A black quad 1 m over a plane under an overhead hard sun, alpha-masked by 16 random columns of
// alpha 0 or 255 (bilinear filtering puts the 0.5 contour exactly on the column edges). The
// straight-down orthographic camera sees the plane through the holes, and the sun lights it
// through the same holes: the image is the plane's radiance exactly where a column is cut out.
TEST(PathTracerMaterials, AlphaMaskedQuadPassesTheSunThroughItsCutOutTexelsOnly) {
    constexpr uint32_t kColumns = 16;
    const bool open[kColumns] = {true, false, false, true, true, true, false, true,
                                 false, false, true, false, true, true, false, false};
    std::vector<uint8_t> texels;
    uint32_t holes = 0;
    for (bool o : open) {
        texels.insert(texels.end(), {255, 255, 255, uint8_t(o ? 0 : 255)});
        holes += o ? 1 : 0;
    }
    ReferenceScene scene;
    scene.sun = {.toSun = {0, 1, 0}, .color = glm::vec3(1.0f), .intensity = 2.0f, .angularDiameterDeg = 0.0f};
    const glm::vec3 albedo(0.5f, 0.4f, 0.3f);
    ReferenceMaterial mask = diffuse(glm::vec3(0.0f));
    mask.alpha = ReferenceAlpha::Mask;
    mask.alphaCutoff = 0.5f;
    mask.baseColorTexture = texture(kColumns, 1, texels, true);
    scene.meshes.push_back({.mesh = quad(1.0f, 1.0f), .material = mask});
    scene.planes.push_back({0.0f, diffuse(albedo), true});
    setTopCamera(scene);
    const auto tracer = makeTracer(scene);
    ASSERT_TRUE(tracer);
    constexpr uint32_t kWidth = 64, kHeight = 8; // 4 pixel columns per texel column
    PathTracerOptions o = options(kWidth, kHeight, 1, false);
    o.maxDepth = 1;
    const PathTracedImage image = tracer->render(o);
    const glm::vec3 lit = albedo * scene.sun.intensity;
    uint32_t litPixels = 0, wrong = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 p = pixelOnPlane(scene, x, y, kWidth, kHeight, 1.0);
            const uint32_t column = uint32_t(std::floor((p.x + 1.0) * 0.5 * kColumns));
            const glm::vec3 want = open[column] ? lit : glm::vec3(0.0f);
            const glm::vec3 got(image.mean.at(x, y));
            if (glm::length(got - want) > 1e-5f) ++wrong;
            litPixels += got.g > 0.5f * lit.g ? 1 : 0;
        }
    EXPECT_EQ(wrong, 0u);
    // The light passed is exactly the cut-out texels' share of the quad.
    EXPECT_EQ(double(litPixels) / double(kWidth * kHeight), double(holes) / double(kColumns));

    // sunVisibility takes the same alpha test: through a hole it sees the plane, fully lit.
    const ImageF visibility = tracer->sunVisibility(o, 1);
    for (uint32_t x = 0; x < kWidth; ++x) {
        const glm::dvec3 p = pixelOnPlane(scene, x, 0, kWidth, kHeight, 1.0);
        if (open[uint32_t(std::floor((p.x + 1.0) * 0.5 * kColumns))]) {
            EXPECT_EQ(visibility.at(x, 0).r, 1.0f) << x;
        }
    }
}

// ReferenceRenderer, the hard-sun reference, on the same two alpha scenes: the mask leaves the
// same columns, and a blended quad of opacity 0.4 is composited once (0.6 of the plane, exactly).
TEST(ReferenceRendererMaterials, MaskCutsTheSameTexelsAndBlendCompositesOneLayer) {
    constexpr uint32_t kColumns = 8;
    const bool open[kColumns] = {true, false, true, true, false, false, true, false};
    std::vector<uint8_t> texels;
    for (bool o : open) texels.insert(texels.end(), {255, 255, 255, uint8_t(o ? 0 : 255)});
    for (bool blend : {false, true}) {
        ReferenceScene scene;
        scene.sun = {.toSun = {0, 1, 0}, .color = glm::vec3(1.0f), .intensity = 2.0f, .angularDiameterDeg = 0.0f};
        ReferenceMaterial top = diffuse(glm::vec3(0.0f));
        if (blend) {
            top.alpha = ReferenceAlpha::Blend;
            top.opacity = 0.4f;
        } else {
            top.alpha = ReferenceAlpha::Mask;
            top.baseColorTexture = texture(kColumns, 1, texels, true);
        }
        scene.meshes.push_back({.mesh = quad(1.0f, 1.0f), .material = top, .castShadows = !blend});
        scene.planes.push_back({0.0f, diffuse(glm::vec3(0.5f)), true});
        setTopCamera(scene);
        const ReferenceRenderer renderer(scene);
        constexpr uint32_t kWidth = 32, kHeight = 4;
        const ImageF image = renderer.render(kWidth, kHeight, {.threads = kThreads});
        const ReferenceAovs aovs = renderer.renderAovs(kWidth, kHeight, {.threads = kThreads});
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 p = pixelOnPlane(scene, x, 1, kWidth, kHeight, 1.0);
            const bool hole = open[uint32_t(std::floor((p.x + 1.0) * 0.5 * kColumns))];
            const float want = blend ? 0.6f * 1.0f : hole ? 1.0f : 0.0f; // the lit plane is 0.5 x 2
            EXPECT_NEAR(image.at(x, 1).r, want, 1e-6f) << x << (blend ? " blend" : " mask");
            // Sunlit either way: the quad's own top, or the plane through the hole.
            EXPECT_EQ(aovs.lit[size_t(kWidth) + x], 1) << x;
        }
    }
}

// A black quad of opacity 0.5 over a lit plane: the engine's over-blend gives half the plane's
// radiance. Not casting shadows, the quad halves what the camera sees; casting them, it halves
// the sunlight as well (a quarter: what a half-transparent sheet does, unlike the engine's shadow
// map, which treats blended casters as opaque).
TEST(PathTracerMaterials, BlendedHalfOpaqueQuadShowsHalfThePlane) {
    for (bool casts : {false, true}) {
        ReferenceScene scene;
        scene.sun = {.toSun = {0, 1, 0}, .color = glm::vec3(1.0f), .intensity = 1.0f, .angularDiameterDeg = 0.0f};
        ReferenceMaterial blend = diffuse(glm::vec3(0.0f));
        blend.alpha = ReferenceAlpha::Blend;
        blend.opacity = 0.5f;
        scene.meshes.push_back({.mesh = quad(1.0f, 1.0f), .material = blend, .castShadows = casts});
        scene.planes.push_back({0.0f, diffuse(glm::vec3(0.5f)), true});
        setTopCamera(scene);
        const auto tracer = makeTracer(scene);
        ASSERT_TRUE(tracer);
        PathTracerOptions o = options(32, 32, 16, true);
        o.maxDepth = 1;
        const PathTracedImage image = tracer->render(o);
        double sum = 0.0;
        for (uint32_t y = 0; y < 32; ++y)
            for (uint32_t x = 0; x < 32; ++x) sum += image.mean.at(x, y).g;
        const double n = 32.0 * 32.0 * 16.0, mean = sum / (32.0 * 32.0);
        const double p = casts ? 0.25 : 0.5, want = 0.5 * p;
        const double sigma = 0.5 * std::sqrt(p * (1.0 - p) / n); // each sample is 0.5 or 0
        std::printf("casts %d: mean %.5f, want %.5f +- %.5f\n", int(casts), mean, want, sigma);
        EXPECT_NEAR(mean, want, 4.0 * sigma);
        // Stochastic, yet a hash of pixel, sample and ray: one thread gives the same bits.
        o.threads = 1;
        EXPECT_EQ(tracer->render(o).mean.rgba, image.mean.rgba);
    }
}

// A constant normal map tilting the normal by theta toward +x (tangent space (sin, 0, cos),
// stored in 8 bits) shades like the plane rotated by the decoded angle, under a hard sun alone.
TEST(PathTracerMaterials, ConstantNormalMapShadesLikeARotatedPlane) {
    const double theta = glm::radians(30.0);
    const uint8_t texel[4] = {uint8_t(std::lround((std::sin(theta) + 1.0) * 0.5 * 255.0)), 128,
                              uint8_t(std::lround((std::cos(theta) + 1.0) * 0.5 * 255.0)), 255};
    const glm::dvec3 m = glm::normalize(glm::dvec3(texel[0], texel[1], texel[2]) / 255.0 * 2.0 - 1.0);
    // Tangent +x, bitangent cross(+y, +x) = -z, normal +y.
    const glm::dvec3 tilted = glm::normalize(glm::dvec3(m.x, m.z, -m.y));
    const double phi = glm::radians(55.0);
    const glm::dvec3 toSun(std::sin(phi), std::cos(phi), 0.0);
    const double albedo = 0.7;
    for (double sign : {1.0, -1.0}) { // the sun on the tilt's side, then across the vertical
        ReferenceScene scene;
        const glm::dvec3 l(sign * toSun.x, toSun.y, toSun.z);
        scene.sun = {.toSun = glm::vec3(l), .color = glm::vec3(1.0f), .intensity = 1.5f, .angularDiameterDeg = 0.0f};
        ReferenceMaterial mat = diffuse(glm::vec3(float(albedo)));
        mat.normalTexture = texture(1, 1, {texel[0], texel[1], texel[2], texel[3]}, false);
        scene.meshes.push_back({.mesh = quad(0.0f, 1.0f), .material = mat});
        setTopCamera(scene);
        const auto tracer = makeTracer(scene);
        ASSERT_TRUE(tracer);
        PathTracerOptions o = options(16, 16, 1, false);
        o.maxDepth = 1;
        const PathTracedImage image = tracer->render(o);
        const double want = albedo * 1.5 * std::max(0.0, glm::dot(tilted, l));
        for (uint32_t y = 0; y < 16; ++y)
            for (uint32_t x = 0; x < 16; ++x) EXPECT_NEAR(image.mean.at(x, y).r, want, 1e-5 * want) << x << "," << y;
        std::printf("sun %+.0f deg: %.5f (flat plane %.5f)\n", sign * 55.0, image.mean.at(8, 8).r, albedo * 1.5 * l.y);
    }
}

} // namespace
} // namespace penumbra
