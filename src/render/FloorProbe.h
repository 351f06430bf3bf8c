// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/render/FloorCase.h"
#include "render/vulkan/GpuResources.h"

#include <map>
#include <string>

namespace penumbra {

class PipelineCache;
class VulkanDevice;

// Records the micro-benchmarks of FloorCase into a frame's command buffer. Targets, textures
// and vertex buffers are made on first use and kept for the probe's life.
class FloorProbe {
public:
    FloorProbe(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines);
    ~FloorProbe();
    FloorProbe(const FloorProbe&) = delete;
    FloorProbe& operator=(const FloorProbe&) = delete;

    // Prepares what `c` needs (outside any frame: it may upload); an unsupported case is an error.
    Status prepare(const FloorCase& c);
    // Records the case; prepare() must have succeeded for it.
    void record(VkCommandBuffer cmd, const FloorCase& c);

private:
    GpuImage& target(VkFormat format, uint32_t width, uint32_t height, bool depth);
    uint32_t pipeline(const FloorCase& c, VkFormat colour, VkFormat depth);
    const GpuBuffer& vertices(FloorKind kind, uint32_t count, uint32_t width, uint32_t height);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    VkDescriptorSet mSets[2] = {}; // textures of Fetches: [0] RGBA16F + D16, [1] RGBA8 + D16
    VkSampler mSampler = VK_NULL_HANDLE;
    VkSampler mCompareSampler = VK_NULL_HANDLE;
    GpuImage mTextures[3]; // RGBA16F, RGBA8, D16
    std::map<std::string, GpuImage> mTargets;
    std::map<std::string, GpuBuffer> mVertices;
    std::map<std::string, uint32_t> mPipelineIds;
};

} // namespace penumbra
