// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace penumbra {

// One micro-benchmark of the device (`--bench floor`): the least work of one kind that a pass
// can do, timed alone so that its unit cost (per vertex, triangle, fragment, fetch or byte) can
// be read off and a pass's floor modelled from its counts (PassCounters).
enum class FloorKind : uint8_t {
    Vertices,        // `count` vertices as degenerate triangles (shaded, never rasterized)
    Triangles,       // `count` triangles of about one pixel spread over the target, depth-only
    CulledTriangles, // as Triangles, facing away (culled after the vertex stage)
    DepthLayers,     // `count` screen-covering depth-only layers, each in front of the last
    ColorLayers,     // `count` screen-covering flat-colour layers (no depth)
    Fetches,         // one screen-covering layer with `count` texture reads per fragment
    LoadColor,       // one flat-colour layer that loads the old contents first (loadOp LOAD)
    Draws,           // `count` draws of one one-pixel triangle each, new push constants per draw
};

enum class FloorFormat : uint8_t {
    PositionOnly, // Vertices: the position of the 48-byte vertex (shadow and depth passes)
    FullVertex,   // Vertices: every attribute of the 48-byte vertex (scene pass)
    D16,          // DepthLayers: D16_UNORM target; Fetches: textureGather with comparison
    D32,          // DepthLayers: D32_SFLOAT target
    Rgba16f,      // ColorLayers / LoadColor target, or the texture Fetches read
    Rgba8,
};

struct FloorCase {
    FloorKind kind = FloorKind::ColorLayers;
    FloorFormat format = FloorFormat::Rgba8;
    uint32_t count = 1;
    uint32_t width = 1280; // target size
    uint32_t height = 720;
};

} // namespace penumbra
