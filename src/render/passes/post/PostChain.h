// SPDX-License-Identifier: MIT
#pragma once
#include "render/graph/FrameGraph.h"
#include "render/passes/post/PostEffect.h"
#include "render/vulkan/FrameLoop.h"

#include <memory>
#include <vector>

namespace penumbra {

class AutoExposureEffect;
class PipelineCache;
class VulkanDevice;

// The post chain: its effects (registered in PostChain.cpp, in the order they declare) wired by a
// FrameGraph between the scene's HDR image and the frame target.
class PostChain {
public:
    PostChain(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines);
    ~PostChain();
    PostChain(const PostChain&) = delete;
    PostChain& operator=(const PostChain&) = delete;

    // `hdr` is in SHADER_READ_ONLY_OPTIMAL, visible to fragment shaders, and is left so (every
    // use ordered before the fragment stage); the target ends in COLOR_ATTACHMENT_OPTIMAL,
    // written at the colour-output stage. `dt`: seconds since the last frame.
    void record(VkCommandBuffer cmd, uint32_t frameIndex, const GpuImage& hdr, const FrameTarget& target,
                const RenderSettings& settings, float dt, Graveyard& graveyard);
    const AutoExposureEffect& autoExposure() const { return *mAutoExposure; }
    // The last recorded frame's passes in execution order.
    std::vector<std::string> schedule() const { return mGraph.schedule(); }

private:
    VulkanDevice& mDevice;
    GpuResources& mResources;
    FrameGraph mGraph;
    std::vector<std::unique_ptr<PostEffect>> mEffects;
    AutoExposureEffect* mAutoExposure = nullptr;
};

} // namespace penumbra
