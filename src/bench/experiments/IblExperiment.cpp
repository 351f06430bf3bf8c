// SPDX-License-Identifier: MIT
// ibl: the GPU's image-based lighting against brute-force convolution of the same environment on
// the CPU (src/reference/IblReference: every texel summed, no importance sampling), per cube size
// and GGX sample count, with the full rebuild's cost; and the split sum's own error (its
// prefiltered lobe assumes n = v = r) against the true reflection integral.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "penumbra/hierarchy/Components.h"
#include "reference/IblReference.h"
#include "render/DfgLut.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace penumbra {
namespace {

using Case = std::vector<std::pair<std::string, std::string>>;
constexpr double kPi = 3.14159265358979;

double luminance(glm::dvec3 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

CubemapF toCubemap(const CubeImage& c) {
    CubemapF out;
    out.size = c.size;
    out.faces = c.faces;
    return out;
}

// Mean |gpu - cpu| / cpu in luminance over every `step`-th texel (in x and y) of a map.
template <typename Cpu>
double mapError(const OctahedralImage& gpu, uint32_t step, Cpu&& cpu) {
    double sum = 0.0;
    int n = 0;
    for (uint32_t y = step / 2; y < gpu.size; y += step)
        for (uint32_t x = step / 2; x < gpu.size; x += step) {
            const glm::dvec3 want = cpu(octahedralTexelDirection(x, y, gpu.size));
            if (luminance(want) <= 1e-9) continue;
            const glm::dvec3 got(gpu.texels[size_t(y) * gpu.size + x]);
            sum += std::abs(luminance(got) - luminance(want)) / luminance(want);
            n++;
        }
    return n ? sum / n : 0.0;
}

class IblExperiment final : public Experiment {
public:
    std::string name() const override { return "ibl"; }
    std::string description() const override {
        return "image-based lighting: cube size x GGX samples against brute-force CPU convolution, and the split sum's error";
    }
    std::vector<Case> cases(bool quick) const override {
        std::vector<Case> out;
        for (int size : quick ? std::vector<int>{32} : std::vector<int>{16, 32, 64, 128})
            for (int samples : quick ? std::vector<int>{16} : std::vector<int>{8, 32, 128})
                out.push_back({{"ibl.environmentSize", std::to_string(size)},
                               {"ibl.specularSize", std::to_string(size)},
                               {"ibl.samples", std::to_string(samples)}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        HierarchyContext& s = c.scene();
        const glm::vec3 toSun = glm::normalize(glm::vec3(0.3f, std::sin(glm::radians(15.0f)), 0.9f));
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{.rotation = glm::quatLookAt(-toSun, glm::vec3(0, 1, 0))});
        s.add(mSun, Light{.type = LightType::Directional, .intensity = 1.0f});
        mCamera = s.createEntity("camera");
        s.add(mCamera, Transform{.position = {0.0f, 2.0f, 0.0f}});
        s.add(mCamera, Camera{.verticalFovRad = glm::radians(60.0f)});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        RenderSettings& settings = c.settings();
        settings.sky.model = int(SkyModel::Physical);
        settings.material.model = int(ShadingModel::Pbr);
        settings.ibl.enabled = true;
        settings.ibl.rebuildAtOnce = true; // time the whole rebuild
        settings.ibl.alwaysUpdate = true;
        c.measure(mCamera, row, {});
        const IblImages gpu = c.render().captureIbl();
        const CubemapF env = toCubemap(gpu.environment);
        const double irradiance =
            mapError(gpu.irradiance, 1, [&](glm::dvec3 n) { return irradianceBruteForce(env, n) / kPi; });
        const auto sh = projectSh9(env);
        const double sh9 = mapError(gpu.irradiance, 1, [&](glm::dvec3 n) { return sh9Irradiance(sh, n) / kPi; });
        double prefilter = 0.0;
        const uint32_t mips = uint32_t(gpu.prefiltered.size());
        for (uint32_t m = 1; m < mips; ++m) {
            const double roughness = double(m) / double(mips - 1);
            const OctahedralImage& level = gpu.prefiltered[m];
            prefilter += mapError(level, std::max(1u, level.size / 8),
                                   [&](glm::dvec3 r) { return prefilteredGgxBruteForce(env, r, roughness); });
        }
        prefilter /= std::max(1u, mips - 1);
        row.metrics = {{"irradiance_error", irradiance},
                       {"sh9_vs_brute_force", sh9},
                       {"prefilter_error", prefilter},
                       {"ibl_ms", row.gpuMedianMs[size_t(PassId::Sky)]}};
        splitSumErrors(env, row);
        settings.ibl.rebuildAtOnce = false;
        settings.ibl.alwaysUpdate = false;
        return {};
    }
    void tearDown(BenchContext& c) override {
        c.scene().destroyEntity(mSun);
        c.scene().destroyEntity(mCamera);
    }
    ChartSpec chart() const override {
        return {.xLabel = "full IBL rebuild, GPU ms",
                .xMetric = "ibl_ms",
                .yMetric = "prefilter_error",
                .yLabel = "prefiltered GGX: mean relative error vs brute force",
                .title = "IBL: cube size x samples against error",
                .logY = true};
    }

private:
    // The split sum (the CPU's own prefiltered lobe times f0 A + B) against the true reflection,
    // for a white metal, at normal and grazing views, averaged over normals and roughness.
    static void splitSumErrors(const CubemapF& env, BenchRow& row) {
        const glm::dvec3 normals[] = {{0, 1, 0}, {0.7071, 0.7071, 0}, {0, 0.7071, 0.7071}, {1, 0, 0}, {0, 0, -1},
                                      {-0.5774, 0.5774, 0.5774}};
        for (double viewDeg : {0.0, 45.0, 80.0}) {
            double sum = 0.0;
            int n = 0;
            for (const glm::dvec3& normal : normals)
                for (double roughness : {0.2, 0.5, 0.8}) {
                    const glm::dvec3 nn = glm::normalize(normal);
                    const glm::dvec3 t = glm::normalize(glm::cross(nn, std::abs(nn.y) < 0.9 ? glm::dvec3(0, 1, 0)
                                                                                              : glm::dvec3(1, 0, 0)));
                    const double a = glm::radians(viewDeg);
                    const glm::dvec3 v = std::cos(a) * nn + std::sin(a) * t;
                    const glm::dvec3 truth = specularReflectionBruteForce(env, nn, v, glm::dvec3(1.0), roughness);
                    const glm::dvec3 r = 2.0 * glm::dot(nn, v) * nn - v;
                    const glm::vec2 ab = dfgTerms(float(std::cos(a)), float(roughness), 512);
                    const glm::dvec3 split = prefilteredGgxBruteForce(env, r, roughness) * double(ab.x + ab.y);
                    if (luminance(truth) <= 1e-9) continue;
                    sum += std::abs(luminance(split) - luminance(truth)) / luminance(truth);
                    n++;
                }
            row.metrics.push_back({"splitsum_error_view" + std::to_string(int(viewDeg)), n ? sum / n : 0.0});
        }
    }

    Entity mSun, mCamera;
};

} // namespace

std::unique_ptr<Experiment> makeIblExperiment() { return std::make_unique<IblExperiment>(); }

} // namespace penumbra
