// SPDX-License-Identifier: MIT
#include "bench/FloorModel.h"

#include "penumbra/render/RenderContext.h"

#include <algorithm>

namespace penumbra {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Units one case does: what its cost is divided by.
double units(const FloorCase& c) {
    const double pixels = double(c.width) * c.height;
    switch (c.kind) {
    case FloorKind::Vertices: return double(c.count / 3 * 3);
    case FloorKind::Triangles:
    case FloorKind::CulledTriangles: return double(c.count);
    case FloorKind::DepthLayers:
    case FloorKind::ColorLayers: return double(c.count) * pixels;
    case FloorKind::Fetches: return double(c.count) * pixels;
    case FloorKind::LoadColor: return pixels * (c.format == FloorFormat::Rgba16f ? 8.0 : 4.0);
    case FloorKind::Draws: return double(c.count);
    }
    return 1.0;
}

} // namespace

std::string describe(const FloorCase& c) {
    static const char* kinds[] = {"vertices", "triangles", "culled", "depth", "colour", "fetches", "load", "draws"};
    static const char* formats[] = {"position", "full", "d16", "d32", "rgba16f", "rgba8"};
    return std::string(kinds[int(c.kind)]) + "." + formats[int(c.format)];
}

std::vector<FloorCase> floorCases(uint32_t width, uint32_t height, bool quick) {
    const uint32_t big = quick ? 1 : 4; // sizes scale with this; the slope needs two sizes apart
    std::vector<FloorCase> out;
    auto pair = [&](FloorKind kind, FloorFormat format, uint32_t a, uint32_t b) {
        out.push_back({kind, format, a, width, height});
        out.push_back({kind, format, b, width, height});
    };
    pair(FloorKind::Vertices, FloorFormat::PositionOnly, 30000 * big, 90000 * big);
    pair(FloorKind::Vertices, FloorFormat::FullVertex, 30000 * big, 90000 * big);
    pair(FloorKind::Triangles, FloorFormat::D16, 10000 * big, 30000 * big);
    pair(FloorKind::CulledTriangles, FloorFormat::D16, 10000 * big, 30000 * big);
    pair(FloorKind::DepthLayers, FloorFormat::D16, 1, 1 + 2 * big);
    pair(FloorKind::DepthLayers, FloorFormat::D32, 1, 1 + 2 * big);
    pair(FloorKind::ColorLayers, FloorFormat::Rgba16f, 1, 1 + 2 * big);
    pair(FloorKind::ColorLayers, FloorFormat::Rgba8, 1, 1 + 2 * big);
    pair(FloorKind::Fetches, FloorFormat::D16, 1, 1 + 3 * big);
    pair(FloorKind::Fetches, FloorFormat::Rgba16f, 1, 1 + 3 * big);
    pair(FloorKind::Fetches, FloorFormat::Rgba8, 1, 1 + 3 * big);
    pair(FloorKind::Draws, FloorFormat::D16, 100 * big, 300 * big);
    out.push_back({FloorKind::ColorLayers, FloorFormat::Rgba16f, 1, width, height}); // LoadColor's base
    out.push_back({FloorKind::LoadColor, FloorFormat::Rgba16f, 1, width, height});
    return out;
}

Result<FloorSample> measureFloorCase(RenderContext& render, const FloorCase& c, int frames) {
    auto timing = render.measureFloor(c, frames + 2);
    if (!timing) return timing.error();
    // The first two frames build pipelines and warm caches.
    std::vector<double> ms(timing->ms.begin() + 2, timing->ms.end());
    return FloorSample{c, median(ms), timing->counters};
}

UnitCosts unitCostsFrom(const std::vector<FloorSample>& samples) {
    auto slope = [&](FloorKind kind, FloorFormat format) {
        const FloorSample* a = nullptr;
        const FloorSample* b = nullptr;
        for (const FloorSample& s : samples) {
            if (s.c.kind != kind || s.c.format != format) continue;
            if (!a || s.c.count < a->c.count) a = &s;
            if (!b || s.c.count > b->c.count) b = &s;
        }
        if (!a || !b || a == b || units(b->c) <= units(a->c)) return 0.0;
        return std::max(0.0, (b->ms - a->ms) * 1e6 / (units(b->c) - units(a->c)));
    };
    UnitCosts u;
    u.vertexPosition = slope(FloorKind::Vertices, FloorFormat::PositionOnly);
    u.vertexFull = slope(FloorKind::Vertices, FloorFormat::FullVertex);
    u.triangle = slope(FloorKind::Triangles, FloorFormat::D16);
    u.culledTriangle = slope(FloorKind::CulledTriangles, FloorFormat::D16);
    u.depthFragment = slope(FloorKind::DepthLayers, FloorFormat::D16);
    u.colourFragment = slope(FloorKind::ColorLayers, FloorFormat::Rgba16f);
    u.gatherD16 = slope(FloorKind::Fetches, FloorFormat::D16);
    u.fetchRgba16f = slope(FloorKind::Fetches, FloorFormat::Rgba16f);
    u.draw = slope(FloorKind::Draws, FloorFormat::D16);
    const FloorSample* flat = nullptr;
    const FloorSample* load = nullptr;
    for (const FloorSample& s : samples) {
        if (s.c.kind == FloorKind::LoadColor) load = &s;
        if (s.c.kind == FloorKind::ColorLayers && s.c.format == FloorFormat::Rgba16f && s.c.count == 1) flat = &s;
    }
    if (flat && load) u.loadByte = std::max(0.0, (load->ms - flat->ms) * 1e6 / units(load->c));
    return u;
}

Result<UnitCosts> measureUnitCosts(RenderContext& render, uint32_t width, uint32_t height, bool quick) {
    std::vector<FloorSample> samples;
    for (const FloorCase& c : floorCases(width, height, quick)) {
        auto s = measureFloorCase(render, c, quick ? 3 : 9);
        if (!s) return s.error();
        samples.push_back(*s);
    }
    return unitCostsFrom(samples);
}

double passFloorMs(const UnitCosts& u, const PassCounters& counters, const PassShape& shape) {
    const double vertices = double(counters.vertexShaderInvocations) * (shape.fullVertex ? u.vertexFull : u.vertexPosition);
    const double triangles = double(counters.clippingPrimitives);
    const double setup = triangles * ((1.0 - shape.culledShare) * u.triangle + shape.culledShare * u.culledTriangle);
    const double fragments =
        double(counters.fragmentShaderInvocations) * shape.fragmentCost + shape.depthOnlyFragments * u.depthFragment;
    return (vertices + setup + fragments + shape.draws * u.draw) * 1e-6;
}

} // namespace penumbra
