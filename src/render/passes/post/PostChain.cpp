// SPDX-License-Identifier: MIT
#include "render/passes/post/PostChain.h"

#include "penumbra/render/PhysicalCamera.h"
#include "render/passes/post/AutoExposureEffect.h"
#include "render/passes/post/ToneMapEffect.h"
#include "render/vulkan/VkCheck.h"

#include <cstdio>
#include <cstdlib>

namespace penumbra {

PostChain::PostChain(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines)
    : mDevice(device), mResources(resources) {
    // The effects, in the order they declare their passes (the graph orders the passes by what
    // they read). A new effect: its file under passes/post/ and one line here.
    auto exposure = std::make_unique<AutoExposureEffect>(device, resources, pipelines);
    mAutoExposure = exposure.get();
    mEffects.push_back(std::move(exposure));
    mEffects.push_back(std::make_unique<ToneMapEffect>(device, pipelines));
}

PostChain::~PostChain() {
    mEffects.clear();
    mGraph.destroy(mResources);
}

void PostChain::record(VkCommandBuffer cmd, uint32_t frameIndex, const GpuImage& hdr, const FrameTarget& target,
                       const RenderSettings& settings, float dt, Graveyard& graveyard) {
    mGraph.reset(target.extent);
    PostFrame frame{.graph = mGraph, .settings = settings, .frameIndex = frameIndex, .dt = dt};
    const GraphState hdrState{.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              .visibleStages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              .visibleAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    frame.hdr = mGraph.importImage("hdr", {hdr.image, hdr.view, hdr.desc.extent, hdr.desc.format},
                                   VK_IMAGE_ASPECT_COLOR_BIT, hdrState, hdrState, false);
    // The target's last use (presentation or the last frame's readback) ends at the colour-output
    // stage, which the swapchain's acquire semaphore also waits on.
    frame.target = mGraph.importImage(
        "target", {target.image, target.view, target.extent, target.format}, VK_IMAGE_ASPECT_COLOR_BIT,
        {.writeStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT},
        {.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
         .visibleStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
         .visibleAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
        true);
    frame.targetFormat = target.format;
    frame.exposureScale = exposureScale(settings);
    for (const auto& effect : mEffects) effect->declare(frame);
    std::string why;
    if (!mGraph.compile(&why)) { // the effects' declarations are the program's, not the user's
        std::fprintf(stderr, "%s\n", why.c_str());
        std::abort();
    }
    mGraph.realize(mResources, graveyard);
    mGraph.execute(cmd);
}

} // namespace penumbra
