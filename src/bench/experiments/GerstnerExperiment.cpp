// SPDX-License-Identifier: MIT
// gerstner: wave count 4..64 x steepness 0..3 (clamp off) -> scene-pass ms against the folded fraction
// (horizontal Jacobian <= 0, CPU formula over the rest grid) and the GPU height error against the
// CPU formula (positions written by the vertex stage itself, water_capture.vert).
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "penumbra/core/Gerstner.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace penumbra {
namespace {

constexpr uint32_t kGridCells = 255; // 256^2 = 65536 vertices, the capture buffer's capacity
constexpr float kGridSize = 60.0f;
constexpr double kTime = 3.0;

class GerstnerExperiment final : public Experiment {
public:
    std::string name() const override { return "gerstner"; }
    std::string description() const override {
        return "Gerstner wave count 4..64 x steepness 0..3 (clamp off): ms vs folded fraction and height error";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        const std::vector<int> counts = quick ? std::vector<int>{4, 16} : std::vector<int>{4, 8, 16, 32, 64};
        // Sum(Q w A) <= 1 is sufficient, not necessary: waves in different directions rarely
        // crest together, so the sweep runs past 1.5 to show where folding really starts.
        const std::vector<std::string> steep = quick ? std::vector<std::string>{"0.5", "3"}
                                                     : std::vector<std::string>{"0", "0.5", "1", "1.5", "2", "3"};
        for (int n : counts)
            for (const auto& s : steep)
                out.push_back({{"water.waves", std::to_string(n)}, {"water.steepness", s}, {"water.clamp", "false"},
                               {"x.grid", std::to_string(kGridCells)}});
        // Cost against vertex count at the default four waves.
        for (uint32_t cells : quick ? std::vector<uint32_t>{63} : std::vector<uint32_t>{31, 63, 127})
            out.push_back({{"water.waves", "4"}, {"water.steepness", "0.6"}, {"water.clamp", "true"},
                           {"x.grid", std::to_string(cells)}});
        return out;
    }
    Status setUp(BenchContext& c) override {
        mGrid = makePlane(kGridSize, kGridSize, kGridCells);
        auto mesh = c.render().createMesh(mGrid, "bench.water");
        if (!mesh) return mesh.error();
        mMesh = *mesh;
        MaterialDesc d;
        d.name = "bench.water";
        d.vertexShader = "water_capture.vert";
        d.fragmentShader = "water.frag";
        d.cull = CullMode::None;
        d.vertexLayout = VertexLayout::PositionOnly;
        auto material = c.render().createMaterial(d);
        if (!material) return material.error();
        mMaterial = *material;
        HierarchyContext& s = c.scene();
        mSea = s.createEntity("sea");
        s.add(mSea, Transform{});
        s.add(mSea, Render{.mesh = mMesh, .material = mMaterial, .castShadows = false});
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{.rotation = glm::quatLookAt(-glm::normalize(glm::vec3(0.3f, 0.5f, -0.8f)), glm::vec3(0, 1, 0))});
        s.add(mSun, Light{.type = LightType::Directional, .intensity = 2.0f});
        mCamera = s.createEntity("camera");
        const glm::vec3 eye{0, 6, 20};
        s.add(mCamera, Transform{.position = eye, .rotation = glm::quatLookAt(glm::normalize(glm::vec3(0, 0, -10) - eye), glm::vec3(0, 1, 0))});
        s.add(mCamera, Camera{});
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        const WaterSettings& water = c.settings().water;
        const auto cells = uint32_t(c.caseFloat("x.grid", float(kGridCells)));
        if (cells != mCells) {
            c.render().waitIdle();
            c.render().destroy(mMesh);
            mGrid = makePlane(kGridSize, kGridSize, cells);
            auto mesh = c.render().createMesh(mGrid, "bench.water");
            if (!mesh) return mesh.error();
            mMesh = *mesh;
            c.scene().get<Render>(mSea)->mesh = mMesh;
            mCells = cells;
        }
        c.measure(mCamera, row, {.vertexPositions = uint32_t(mGrid.vertices.size())}, kTime);
        const auto& gpu = c.render().capturedPositions();
        double maxHeightError = 0.0;
        uint64_t folded = 0;
        for (size_t i = 0; i < mGrid.vertices.size() && i < gpu.size(); ++i) {
            const glm::vec2 xz{mGrid.vertices[i].position.x, mGrid.vertices[i].position.z};
            const glm::vec3 cpu = gerstnerPosition(water, xz, float(kTime));
            maxHeightError = std::max(maxHeightError, double(std::abs(gpu[i].y - cpu.y)));
            folded += gerstnerJacobian(water, xz, float(kTime)) <= 0.0f ? 1 : 0;
        }
        row.metrics = {{"folded_fraction", double(folded) / double(mGrid.vertices.size())},
                       {"height_error_max_m", maxHeightError}, {"vertices", double(mGrid.vertices.size())}};
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (Entity e : {mSea, mSun, mCamera}) c.scene().destroyEntity(e);
        c.render().destroy(mMaterial);
        c.render().destroy(mMesh);
    }
    ChartSpec chart() const override {
        return {.yMetric = "folded_fraction", .yLabel = "folded fraction (Jacobian <= 0)",
                .title = "Gerstner waves: cost against folding (clamp off)"};
    }

private:
    MeshData mGrid;
    uint32_t mCells = kGridCells;
    MeshHandle mMesh;
    MaterialHandle mMaterial;
    Entity mSea, mSun, mCamera;
};

} // namespace

std::unique_ptr<Experiment> makeGerstnerExperiment() { return std::make_unique<GerstnerExperiment>(); }

} // namespace penumbra
