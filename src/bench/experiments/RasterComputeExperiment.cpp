// SPDX-License-Identifier: MIT
// raster-compute: the same deferred shading (deferred_shading.glsl over the G-buffer and the
// Forward+ tile lists of the `lights` scene) as a fullscreen fragment pass and as a compute
// dispatch -> the lighting pass's GPU ms, the images' difference (they must be identical) and
// the compute/fragment time ratio.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/experiments/LightsSceneRig.h"
#include "penumbra/render/RenderContext.h"

#include <map>

namespace penumbra {
namespace {

class RasterComputeExperiment final : public Experiment {
public:
    std::string name() const override { return "raster-compute"; }
    std::string description() const override {
        return "deferred lighting as a fullscreen fragment pass and as a compute dispatch (same shader code): ms and ratio";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (int n : quick ? std::vector<int>{16} : std::vector<int>{16, 256, 4096})
            for (const char* shading : {"fragment", "compute"})
                out.push_back({{"lights.count", std::to_string(n)},
                               {"render.pipeline", "deferred"},
                               {"render.deferredShading", shading}});
        return out;
    }
    Status setUp(BenchContext& c) override { return mRig.setUp(c); }
    Status run(BenchContext& c, BenchRow& row) override {
        if (Status s = mRig.measure(c, row); !s) return s;
        const auto count = uint32_t(c.settings().lights.count);
        const double ms = row.gpuMedianMs[size_t(PassId::Lighting)];
        row.metrics = {{"lights", double(count)}, {"lighting_ms", ms}};
        const Image8& image = c.render().capturedDisplay();
        if (c.settings().lighting.deferredShading == 0) {
            if (auto f = mFragment.find(count); f != mFragment.end()) {
                const DisplayDifference d = displayDifference(image, f->second.image);
                row.metrics.push_back({"max_diff_vs_fragment", double(d.maxDiff)});
                row.metrics.push_back({"compute_over_fragment", f->second.ms > 0 ? ms / f->second.ms : 0.0});
            }
        } else {
            mFragment[count] = {image, ms};
        }
        return {};
    }
    void tearDown(BenchContext& c) override {
        mRig.tearDown(c);
        mFragment.clear();
    }
    ChartSpec chart() const override {
        return {.xLabel = "point and spot lights",
                .xMetric = "lights",
                .yMetric = "lighting_ms",
                .yLabel = "deferred lighting pass, GPU ms (median)",
                .title = "The same shading as a fragment pass and as a compute dispatch",
                .logY = true,
                .logX = true,
                .seriesKey = "render.deferredShading"};
    }

private:
    struct Measured {
        Image8 image;
        double ms = 0.0;
    };
    LightsSceneRig mRig;
    std::map<uint32_t, Measured> mFragment;
};

} // namespace

std::unique_ptr<Experiment> makeRasterComputeExperiment() { return std::make_unique<RasterComputeExperiment>(); }

} // namespace penumbra
