// SPDX-License-Identifier: MIT
// The physical camera and automatic exposure on the GPU. The HDR image is set through the
// Reference window's override (RenderContext::setHdrOverride), so every case controls its pixels
// exactly; the reference is a CPU histogram and percentile mean of the same HDR readback, and
// the published EV100 formula written out here.
#include "penumbra/render/PhysicalCamera.h"
#include "support/CpuShading.h"
#include "support/HeadlessFixture.h"

#include <cmath>
#include <functional>
#include <limits>

namespace penumbra {
namespace {

constexpr uint32_t kW = 32, kH = 16;
constexpr int kBins = 128;

class Exposure : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        createRender(kW, kH);
        mCamera = addCamera({0, 0, 1}, {0, 0, 0}, 60.0f);
        mSettings.sky.enabled = false;
        mSettings.shadow.enabled = false;
        mSettings.exposure.histogramStride = 1; // every pixel counted (the default reads a quarter)
    }
    static ImageF image(const std::function<glm::vec3(uint32_t, uint32_t)>& pixel) {
        ImageF img;
        img.width = kW;
        img.height = kH;
        img.rgba.resize(size_t(kW) * kH * 4);
        for (uint32_t y = 0; y < kH; ++y)
            for (uint32_t x = 0; x < kW; ++x) img.set(x, y, glm::vec4(pixel(x, y), 1.0f));
        return img;
    }
    // Renders a frame showing `img` at scene time `time` (auto exposure's time step follows it).
    ExposureReadout frame(const ImageF& img, double time, bool capture = false) {
        mRender->setHdrOverride(img);
        renderOnce(mCamera, mSettings, {.display = capture, .hdr = capture}, time);
        return mRender->exposureReadout();
    }

    // The reference: the histogram and windowed mean of `hdr` as AutoExposureSettings define them.
    struct CpuExposure {
        std::vector<uint32_t> bins = std::vector<uint32_t>(kBins, 0);
        uint32_t pixels = 0;
        double target = 0.0;
    };
    CpuExposure reference(const ImageF& hdr) const {
        const AutoExposureSettings& s = mSettings.exposure;
        const double perEv = kBins / double(s.histogramMaxEv - s.histogramMinEv);
        CpuExposure out;
        const uint32_t stride = uint32_t(s.histogramStride);
        for (uint32_t y = 0; y < hdr.height; y += stride)
            for (uint32_t x = 0; x < hdr.width; x += stride) {
                const glm::dvec3 c = glm::max(glm::dvec3(glm::vec3(hdr.at(x, y))), glm::dvec3(0.0));
                const double nits = (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) * kNitsPerUnit;
                if (!std::isfinite(nits)) continue;
                int bin = 0;
                if (nits > 0.0) bin = std::clamp(int(std::floor((std::log2(nits * 100.0 / 12.5) - s.histogramMinEv) * perEv)), 0, kBins - 1);
                out.bins[size_t(bin)]++;
                out.pixels++;
            }
        const double lo = s.lowPercent / 100.0 * out.pixels, hi = s.highPercent / 100.0 * out.pixels;
        double cumulative = 0.0, sum = 0.0, weight = 0.0;
        for (int b = 0; b < kBins; ++b) {
            const double w = std::max(std::min(cumulative + out.bins[size_t(b)], hi) - std::max(cumulative, lo), 0.0);
            sum += w * (s.histogramMinEv + (b + 0.5) / perEv);
            weight += w;
            cumulative += out.bins[size_t(b)];
        }
        out.target = std::clamp(sum / weight, double(s.minEv), double(s.maxEv));
        return out;
    }
    static float scaleAt(double ev, float compensation) {
        return float(kNitsPerUnit / (1.2 * std::exp2(ev)) * std::exp2(double(compensation)));
    }

    RenderSettings mSettings;
    Entity mCamera;
};

// Log-uniform luminance over 5 decades, tinted, from a fixed sequence.
glm::vec3 spread(uint32_t x, uint32_t y) {
    uint32_t h = (x * 73856093u) ^ (y * 19349663u);
    h = h * 1664525u + 1013904223u;
    const float u = float(h >> 8) / float(1u << 24);
    const float nits = std::pow(10.0f, -1.0f + 5.0f * u);
    return glm::vec3(1.0f, 0.8f, 0.6f) * (nits / kNitsPerUnit);
}

TEST_F(Exposure, PhysicalCameraScalesByEv100) {
    mSettings.camera.mode = int(ExposureMode::Physical);
    mSettings.post.toneMapper = int(ToneMapper::None);
    const ImageF grey = image([](uint32_t, uint32_t) { return glm::vec3(0.18f * 200.0f / kNitsPerUnit); }); // 36 cd/m^2
    struct Case { float n, t, iso, compensation; };
    for (const Case c : {Case{2.0f, 1.0f / 30.0f, 400.0f, 0.0f}, Case{2.8f, 1.0f / 60.0f, 400.0f, 0.0f},
                         Case{1.4f, 1.0f / 15.0f, 800.0f, -1.0f}, Case{4.0f, 1.0f / 8.0f, 100.0f, 1.5f}}) {
        mSettings.camera.aperture = c.n;
        mSettings.camera.shutterTime = c.t;
        mSettings.camera.iso = c.iso;
        mSettings.post.exposureEv = c.compensation;
        frame(grey, 0.0, true);
        const float ev = std::log2(c.n * c.n / c.t * 100.0f / c.iso);
        const float hdr = mRender->capturedHdr().at(5, 5).g;
        const float shown = std::clamp(hdr * kNitsPerUnit / (1.2f * std::exp2(ev)) * std::exp2(c.compensation), 0.0f, 1.0f);
        EXPECT_NEAR(int(mRender->capturedDisplay().pixel(5, 5)[1]), int(toUnorm8(linearToSrgb(shown))), 1)
            << "f/" << c.n << " " << c.t << " s ISO " << c.iso << " (EV100 " << ev << ")";
    }
}

TEST_F(Exposure, AutoMatchesTheCpuHistogramOfTheSameFrame) {
    mSettings.exposure.enabled = true;
    for (int stride : {1, 2, 3}) {
        mSettings.exposure.histogramStride = stride;
        mSettings.exposure.enabled = false; // off and on again: the next frame jumps to its target
        frame(image(spread), 0.0);
        mSettings.exposure.enabled = true;
        const ExposureReadout r = frame(image(spread), 0.0, true);
        const CpuExposure cpu = reference(mRender->capturedHdr());
        ASSERT_EQ(r.histogram.size(), size_t(kBins));
        EXPECT_EQ(r.pixels, cpu.pixels);
        uint32_t moved = 0; // pixels on a bin edge may fall either side in float
        for (int b = 0; b < kBins; ++b) moved += uint32_t(std::abs(int(r.histogram[size_t(b)]) - int(cpu.bins[size_t(b)])));
        EXPECT_LE(moved, 2u);
        EXPECT_TRUE(r.adapted);
        EXPECT_NEAR(r.targetEv100, cpu.target, 0.01);
        EXPECT_EQ(r.ev100, r.targetEv100); // the first frame jumps to its target
        EXPECT_NEAR(r.scale, scaleAt(r.ev100, 0.0f), 1e-4f * r.scale);
        // The tone mapper used that multiplier.
        for (auto [x, y] : {std::pair{3u, 3u}, std::pair{20u, 9u}}) {
            const float hdr = mRender->capturedHdr().at(x, y).r;
            EXPECT_NEAR(int(mRender->capturedDisplay().pixel(x, y)[0]), int(toUnorm8(linearToSrgb(acesNarkowicz(hdr * r.scale)))), 1);
        }
    }
}

TEST_F(Exposure, AdaptsToAStepWithoutOvershootAndThenHoldsStill) {
    mSettings.exposure.enabled = true;
    const ImageF dark = image([](uint32_t, uint32_t) { return glm::vec3(0.5f / kNitsPerUnit); });    // 0.5 cd/m^2
    const ImageF bright = image([](uint32_t, uint32_t) { return glm::vec3(5000.0f / kNitsPerUnit); }); // 5000 cd/m^2
    const double dt = 0.1;
    const float start = frame(dark, 0.0).ev100;
    const float target = reference(bright).target;
    ASSERT_GT(target - start, 12.0f);
    float previous = start;
    int converged = -1;
    for (int k = 1; k <= 40 && converged < 0; ++k) {
        const ExposureReadout r = frame(bright, k * dt);
        // ev_k = target + (start - target) e^(-speedUp k dt), within the snap of 1e-4 EV.
        const double expected = target + (start - target) * std::exp(-mSettings.exposure.speedUp * k * dt);
        EXPECT_NEAR(r.ev100, expected, 2e-3 + (r.ev100 == target ? 1e-4 : 0.0)) << "frame " << k;
        EXPECT_GE(r.ev100, previous) << "frame " << k;
        EXPECT_LE(r.ev100, target) << "overshoot at frame " << k;
        previous = r.ev100;
        if (r.ev100 == target) converged = k;
    }
    ASSERT_GT(converged, 0) << "not converged in 4 s";
    // A static scene: the exposure does not move at all.
    for (int k = 1; k <= 5; ++k) EXPECT_EQ(frame(bright, (40 + k) * dt).ev100, target);
    // Darkening is slower (speedDown < speedUp): after 1 s it has come less far.
    const float down = frame(dark, 100.0).ev100; // a step of more than 1 s counts as 1/60 s
    const float afterOneSecond = [&] {
        float ev = down;
        for (int k = 1; k <= 10; ++k) ev = frame(dark, 100.0 + k * dt).ev100;
        return ev;
    }();
    // ev = start + (down - start) e^(-speedDown t): after 1 s 63 % of the way, brightening's 95 %.
    EXPECT_NEAR(afterOneSecond, start + (down - start) * std::exp(-mSettings.exposure.speedDown * 1.0), 2e-3);
    const double covered = (down - afterOneSecond) / (down - start);
    EXPECT_LT(covered, 1.0 - std::exp(-mSettings.exposure.speedUp * 1.0));
}

TEST_F(Exposure, AllBlackFrameHoldsTheLeastEv) {
    mSettings.exposure.enabled = true;
    const ExposureReadout r = frame(image([](uint32_t, uint32_t) { return glm::vec3(0.0f); }), 0.0, true);
    EXPECT_EQ(r.pixels, kW * kH);
    EXPECT_EQ(r.histogram[0], kW * kH);
    EXPECT_EQ(r.ev100, mSettings.exposure.minEv);
    EXPECT_TRUE(std::isfinite(r.scale));
    EXPECT_EQ(mRender->capturedDisplay().pixel(7, 7)[0], 0);
}

TEST_F(Exposure, AllNanFrameChangesNothing) {
    mSettings.exposure.enabled = true;
    const ExposureReadout before = frame(image(spread), 0.0);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const ExposureReadout after = frame(image([&](uint32_t, uint32_t) { return glm::vec3(nan); }), 0.1, true);
    ASSERT_TRUE(std::isnan(mRender->capturedHdr().at(2, 2).r)) << "the override did not carry the NaN";
    EXPECT_EQ(after.pixels, 0u);
    EXPECT_EQ(after.ev100, before.ev100);
    EXPECT_EQ(after.scale, before.scale);
    EXPECT_EQ(mRender->capturedDisplay().pixel(2, 2)[1], 0); // shown black, not spread
    // And the next finite frame adapts from there.
    const ExposureReadout next = frame(image(spread), 0.2);
    EXPECT_EQ(next.pixels, kW * kH);
    EXPECT_TRUE(std::isfinite(next.ev100));
}

TEST_F(Exposure, OneMillionNitPixelDoesNotMoveTheExposure) {
    mSettings.exposure.enabled = true;
    const auto plain = [](uint32_t, uint32_t) { return glm::vec3(200.0f / kNitsPerUnit); };
    const float without = frame(image(plain), 0.0).ev100;
    const ExposureReadout with = frame(image([&](uint32_t x, uint32_t y) {
                                           return x == 9 && y == 4 ? glm::vec3(1e6f / kNitsPerUnit) : plain(x, y);
                                       }),
                                       0.1);
    const int hot = int(std::floor((std::log2(1e6 * 8.0) - mSettings.exposure.histogramMinEv) * 4.0)); // 4 bins per EV
    EXPECT_EQ(with.histogram[size_t(hot)], 1u);
    EXPECT_EQ(with.targetEv100, without);
    EXPECT_EQ(with.ev100, without);
}

} // namespace
} // namespace penumbra
