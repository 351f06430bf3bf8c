// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/GpuResources.h"

#include <string>
#include <utility>
#include <vector>

namespace penumbra {

class FrameResources;
class PipelineCache;
class VulkanDevice;

// Fullscreen triangle: exposure, tone mapping, NaN/Inf guard and debug view, written to the
// sRGB frame target (the hardware encodes). Leaves the target in COLOR_ATTACHMENT_OPTIMAL.
class PostPass {
public:
    PostPass(VulkanDevice& device, PipelineCache& pipelines, FrameResources& frame);
    ~PostPass();
    PostPass(const PostPass&) = delete;
    PostPass& operator=(const PostPass&) = delete;

    // Points the pass at the HDR image; no frame may be in flight.
    void setInput(const GpuImage& hdr);
    void record(VkCommandBuffer cmd, const FrameTarget& target, const PostSettings& settings);

private:
    VulkanDevice& mDevice;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    VkDescriptorSet mSet = VK_NULL_HANDLE;
    VkSampler mSampler = VK_NULL_HANDLE;
    // Pipelines by target format and compiled-in options (tone mapper, grading, NaN view).
    std::vector<std::pair<std::string, uint32_t>> mVariants;
};

} // namespace penumbra
