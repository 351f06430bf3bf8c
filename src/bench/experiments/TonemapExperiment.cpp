// SPDX-License-Identifier: MIT
// tonemap: each operator's post-pass cost and its hue shift on a saturated HDR ramp (hue of the
// displayed colour, decoded to linear, against the hue of the HDR input).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"

#include <glm/gtc/packing.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace penumbra {
namespace {

constexpr uint32_t kRampWidth = 256, kRampHeight = 64;

float hueDegrees(glm::vec3 c) {
    const float mx = std::max(c.r, std::max(c.g, c.b)), mn = std::min(c.r, std::min(c.g, c.b));
    const float d = mx - mn;
    if (d <= 0.0f) return 0.0f;
    float h;
    if (mx == c.r) h = std::fmod((c.g - c.b) / d + 6.0f, 6.0f);
    else if (mx == c.g) h = (c.b - c.r) / d + 2.0f;
    else h = (c.r - c.g) / d + 4.0f;
    return 60.0f * h;
}

float srgbToLinear(float s) { return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f); }

// Saturated hues across the rows, intensity 2^-4 .. 2^8 across the columns.
glm::vec3 rampColour(float u, float v) {
    const float hue = v * 360.0f;
    const glm::vec3 k = glm::mod(glm::vec3(5.0f, 3.0f, 1.0f) + hue / 60.0f, 6.0f);
    const glm::vec3 rgb = 1.0f - 0.9f * glm::clamp(glm::min(k, 4.0f - k), 0.0f, 1.0f); // saturation 0.9
    return rgb * std::exp2(-4.0f + 12.0f * u);
}

class TonemapExperiment final : public Experiment {
public:
    std::string name() const override { return "tonemap"; }
    std::string description() const override { return "each tone mapper's post-pass cost and its hue shift on a saturated ramp"; }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool) const override {
        return {{{"tonemap.operator", "none"}}, {{"tonemap.operator", "reinhard"}}, {{"tonemap.operator", "hable"}},
                {{"tonemap.operator", "aces"}}, {{"tonemap.operator", "neutral"}}};
    }
    Status setUp(BenchContext& c) override {
        std::vector<uint16_t> texels;
        for (uint32_t y = 0; y < kRampHeight; ++y)
            for (uint32_t x = 0; x < kRampWidth; ++x) {
                const glm::vec3 col = rampColour((x + 0.5f) / kRampWidth, (y + 0.5f) / kRampHeight);
                for (float f : {col.r, col.g, col.b, 1.0f}) texels.push_back(glm::packHalf1x16(f));
            }
        auto tex = c.render().createTexture({.width = kRampWidth, .height = kRampHeight, .format = TextureFormat::Rgba16Float,
                                             .name = "bench.ramp"},
                                            texels.data(), texels.size() * 2);
        if (!tex) return tex.error();
        mTexture = *tex;
        auto quad = c.render().createMesh(makeQuad(2.0f, 2.0f), "bench.quad");
        if (!quad) return quad.error();
        mQuad = *quad;
        MaterialDesc d;
        d.name = "bench.ramp";
        d.baseColor = glm::vec4(1.0f);
        d.specularStrength = 0.0f;
        d.emissive = 1.0f;
        d.albedoTexture = mTexture;
        auto m = c.render().createMaterial(d);
        if (!m) return m.error();
        mMaterial = *m;
        HierarchyContext& s = c.scene();
        mObject = s.createEntity("ramp");
        s.add(mObject, Transform{});
        s.add(mObject, Render{.mesh = mQuad, .material = mMaterial, .castShadows = false});
        mCamera = s.createEntity("camera");
        // An orthographic-looking framing: the 2x2 quad fills a 90-degree view from distance 1.
        s.add(mCamera, Transform{.position = {0, 0, 1}});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(90.0f)});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        c.settings().sky.enabled = false;
        c.settings().sun.ambientIntensity = 0.0f;
        c.measure(mCamera, row, {.display = true, .hdr = true});
        const Image8& shown = c.render().capturedDisplay();
        const ImageF& hdr = c.render().capturedHdr();
        double sum = 0.0, worst = 0.0;
        uint64_t n = 0;
        for (uint32_t y = 0; y < shown.height; ++y)
            for (uint32_t x = 0; x < shown.width; ++x) {
                const glm::vec3 in = glm::vec3(hdr.at(x, y));
                const uint8_t* p = shown.pixel(x, y);
                const glm::vec3 out{srgbToLinear(p[0] / 255.0f), srgbToLinear(p[1] / 255.0f), srgbToLinear(p[2] / 255.0f)};
                const float mx = std::max(out.r, std::max(out.g, out.b)), mn = std::min(out.r, std::min(out.g, out.b));
                // Hue is meaningful only where the output is neither black, white-clipped nor grey.
                if (mx < 0.02f || mx > 0.98f || (mx - mn) < 0.05f * mx) continue;
                float d = std::abs(hueDegrees(out) - hueDegrees(in));
                d = std::min(d, 360.0f - d);
                sum += d;
                worst = std::max(worst, double(d));
                n++;
            }
        row.metrics = {{"hue_shift_mean_deg", n ? sum / double(n) : 0.0}, {"hue_shift_max_deg", worst},
                       {"pixels_measured", double(n)}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        c.scene().destroyEntity(mObject);
        c.scene().destroyEntity(mCamera);
        c.render().destroy(mMaterial);
        c.render().destroy(mTexture);
        c.render().destroy(mQuad);
    }
    ChartSpec chart() const override {
        return {.yMetric = "hue_shift_mean_deg", .yLabel = "mean hue shift (degrees)",
                .title = "Tone mappers: cost against hue shift on a saturated ramp"};
    }

private:
    TextureHandle mTexture;
    MeshHandle mQuad;
    MaterialHandle mMaterial;
    Entity mObject, mCamera;
};

} // namespace

std::unique_ptr<Experiment> makeTonemapExperiment() { return std::make_unique<TonemapExperiment>(); }

} // namespace penumbra
