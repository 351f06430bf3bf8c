// SPDX-License-Identifier: MIT
// floor: micro-benchmarks of the device (FloorProbe) -> GPU ms of each at two sizes, the unit
// cost between them (ns per vertex, triangle, fragment, fetch or byte) and what the pipeline
// statistics counted. passFloorMs() turns them into a pass's floor (`--bench content`).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/FloorModel.h"

#include <cstdio>

namespace penumbra {
namespace {

class FloorExperiment final : public Experiment {
public:
    std::string name() const override { return "floor"; }
    std::string description() const override {
        return "the device's unit costs: per vertex, triangle, depth/colour fragment, texture fetch, byte loaded";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        // Labels only: the counts do not depend on the size, which setUp() takes from the bench.
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const std::vector<FloorCase> labels = floorCases(1, 1, quick);
        for (size_t i = 0; i < labels.size(); ++i)
            out.push_back({{"x.case", std::to_string(i)}, {"x.name", describe(labels[i])},
                           {"x.count", std::to_string(labels[i].count)}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        mCases = floorCases(c.width(), c.height(), c.options().quick);
        mSamples.clear();
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const size_t i = size_t(std::stoul(c.caseValue("x.case", "0")));
        if (i >= mCases.size()) return Error{"floor: no case " + std::to_string(i)};
        auto sample = measureFloorCase(c.render(), mCases[i], c.options().quick ? 3 : 9);
        if (!sample) return sample.error();
        mSamples.push_back(*sample);
        row.gpuMedianMs.fill(-1.0);
        row.gpuMedianMs[size_t(PassId::Scene)] = sample->ms;
        row.gpuTotalMedianMs = row.gpuTotalP95Ms = sample->ms;
        row.frames = c.options().quick ? 3 : 9;
        const PassCounters& k = sample->counters;
        row.metrics = {{"count", double(mCases[i].count)},
                       {"ms", sample->ms},
                       {"vs_invocations", double(k.vertexShaderInvocations)},
                       {"clip_primitives", double(k.clippingPrimitives)},
                       {"fs_invocations", double(k.fragmentShaderInvocations)}};
        return {};
    }
    Status finish(BenchContext&, const std::vector<BenchRow>&) override {
        const UnitCosts u = unitCostsFrom(mSamples);
        std::printf("%s\n", ("floor unit costs (ns): vertex position " + fmt(u.vertexPosition) + ", vertex full " +
                                  fmt(u.vertexFull) + ", triangle " + fmt(u.triangle) + ", culled triangle " +
                                  fmt(u.culledTriangle) + ", D16 fragment " + fmt(u.depthFragment) +
                                  ", RGBA16F fragment " + fmt(u.colourFragment) + ", D16 gather " + fmt(u.gatherD16) +
                                  ", RGBA16F fetch " + fmt(u.fetchRgba16f) + ", byte loaded " + fmt(u.loadByte) + ", draw " + fmt(u.draw)).c_str());
        return {};
    }
    void tearDown(BenchContext&) override { mSamples.clear(); }
    ChartSpec chart() const override {
        return {.xLabel = "work per case (vertices, triangles, layers or fetches per fragment)",
                .xMetric = "count",
                .yMetric = "ms",
                .yLabel = "GPU ms (median)",
                .title = "The device's floor: time against the amount of each kind of work",
                .logY = true,
                .logX = true,
                .seriesKey = "x.name"};
    }

private:
    static std::string fmt(double v) {
        char b[32];
        std::snprintf(b, sizeof(b), "%.3g", v);
        return b;
    }
    std::vector<FloorCase> mCases;
    std::vector<FloorSample> mSamples;
};

} // namespace

std::unique_ptr<Experiment> makeFloorExperiment() { return std::make_unique<FloorExperiment>(); }

} // namespace penumbra
