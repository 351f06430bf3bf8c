// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/GpuResources.h"

#include <array>
#include <vector>

namespace penumbra {

class FrameResources;
class VulkanDevice;

// What the light passes of one frame reported (LightCounters in lights.glsl).
struct LightCounterValues {
    uint32_t overflowCells = 0; // cells whose list exceeded its capacity and fell back to every light
    uint32_t maxCellCount = 0;  // most lights touching one cell
    uint64_t evaluated = 0;     // lights evaluated summed over pixels (counting variants only)
};

// World-space bounding sphere (xyz centre, w radius) of what a light reaches: its range sphere,
// or for a spot the smallest sphere around its cone (axis length = range, half-angle = outer).
glm::vec4 lightBoundingSphere(const LocalLight& light);

// Point and spot lights on the GPU (bindings 6-9 of every frame set): a device-local copy per
// frame in flight, uploaded through a staging buffer; one light grid (per-cell counts and index
// lists) the cull passes rewrite each frame; and per-frame counters read back by the host.
class LightBuffers {
public:
    LightBuffers(VulkanDevice& device, GpuResources& resources, FrameResources& frame);
    ~LightBuffers();
    LightBuffers(const LightBuffers&) = delete;
    LightBuffers& operator=(const LightBuffers&) = delete;

    // Counters of frame slot `index` from its last run; only after its fence was waited on.
    LightCounterValues counters(uint32_t index) const;
    // Records the upload of `lights` into slot `index` and the reset of its counters. Grows the
    // slot's buffers when needed (its set is rewritten: legal once its fence was waited on).
    void record(VkCommandBuffer cmd, uint32_t index, const std::vector<LocalLight>& lights, const glm::mat4& view);
    // Makes the host able to read the counters after the frame's fence.
    static void recordHostRead(VkCommandBuffer cmd);

    // Whether the grid must be reallocated to hold `cells` cells of `capacity` indices.
    bool gridTooSmall(uint32_t cells, uint32_t capacity) const;
    // Reallocates the grid; no frame may be in flight.
    void resizeGrid(uint32_t cells, uint32_t capacity);
    // Grid writes of the cull passes must not start before earlier frames stopped reading it.
    static void recordGridReuse(VkCommandBuffer cmd);

private:
    struct PerFrame {
        GpuBuffer staging;
        GpuBuffer lights;
        GpuBuffer counters;
        uint32_t capacity = 0;
    };
    void allocateLights(uint32_t index, uint32_t capacity);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    FrameResources& mFrame;
    std::array<PerFrame, kFramesInFlight> mFrames;
    GpuBuffer mGrid;
    uint64_t mGridWords = 0;
};

} // namespace penumbra
