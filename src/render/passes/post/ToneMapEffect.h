// SPDX-License-Identifier: MIT
#pragma once
#include "render/passes/post/PostEffect.h"
#include "render/vulkan/FrameLoop.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

class PipelineCache;
class VulkanDevice;

// Fullscreen triangle: exposure (the push constant's multiplier, or automatic exposure's state),
// tone mapping, NaN/Inf guard and debug view, grading, written to the sRGB frame target (the
// hardware encodes). The chain's last pass: it writes the target.
class ToneMapEffect final : public PostEffect {
public:
    ToneMapEffect(VulkanDevice& device, PipelineCache& pipelines);
    ~ToneMapEffect() override;
    ToneMapEffect(const ToneMapEffect&) = delete;
    ToneMapEffect& operator=(const ToneMapEffect&) = delete;

    void declare(PostFrame& frame) override;

private:
    uint32_t pipeline(VkFormat format, const std::vector<uint32_t>& spec);

    VulkanDevice& mDevice;
    PipelineCache& mPipelines;
    VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    std::array<VkDescriptorSet, kFramesInFlight> mSets{};
    VkSampler mSampler = VK_NULL_HANDLE;
    // Pipelines by target format and compiled-in options (tone mapper, grading, NaN view, auto exposure).
    std::vector<std::pair<std::string, uint32_t>> mVariants;
};

} // namespace penumbra
