// SPDX-License-Identifier: MIT
#pragma once
// The device's unit costs (`--bench floor`) and a pass's floor from its pipeline statistics:
// the time the least work of the same amount would take on this device.
#include "penumbra/core/Result.h"
#include "penumbra/render/FloorCase.h"
#include "penumbra/render/PassCounters.h"

#include <string>
#include <vector>

namespace penumbra {

class RenderContext;

// Nanoseconds per unit, each the slope between two sizes of one micro-benchmark (so fixed
// per-pass costs drop out).
struct UnitCosts {
    double vertexPosition = 0.0; // per vertex shaded, position only (48-byte stride)
    double vertexFull = 0.0;     // per vertex shaded, all four attributes
    double triangle = 0.0;       // per visible one-pixel triangle (setup, binning, one 4x4 block)
    double culledTriangle = 0.0; // per triangle culled as back-facing
    double depthFragment = 0.0;  // per D16 fragment tested and written (depth-only layer)
    double colourFragment = 0.0; // per RGBA16F flat-colour fragment
    double gatherD16 = 0.0;      // per comparison textureGather of a 2048^2 D16 map
    double fetchRgba16f = 0.0;   // per nearest fetch of a 2048^2 RGBA16F texture
    double loadByte = 0.0;       // per byte of an attachment loaded before drawing (loadOp LOAD)
    double draw = 0.0;           // per draw call of one triangle (push constants, draw)
};

struct FloorSample {
    FloorCase c;
    double ms = 0.0; // median GPU ms
    PassCounters counters;
};

// The micro-benchmarks behind UnitCosts, two sizes each (`quick`: smaller sizes, fewer frames).
std::vector<FloorCase> floorCases(uint32_t width, uint32_t height, bool quick);
Result<FloorSample> measureFloorCase(RenderContext& render, const FloorCase& c, int frames);
UnitCosts unitCostsFrom(const std::vector<FloorSample>& samples);
Result<UnitCosts> measureUnitCosts(RenderContext& render, uint32_t width, uint32_t height, bool quick);

// A pass's floor in ms: its vertices, triangles and fragments at the unit costs. `fullVertex`:
// the pass reads every attribute; `fragmentCost`: ns per fragment it shades (its writes and the
// fetches its shader cannot avoid); `culledShare`: the part of its triangles culled as facing
// away; `depthOnlyFragments`: fragments of a pass without a fragment shader (pipeline statistics
// count none there).
struct PassShape {
    bool fullVertex = true;
    double culledShare = 0.0;
    double fragmentCost = 0.0;
    double depthOnlyFragments = 0.0;
    double draws = 0.0; // draw calls the pass records
};
double passFloorMs(const UnitCosts& u, const PassCounters& counters, const PassShape& shape);

std::string describe(const FloorCase& c);

} // namespace penumbra
