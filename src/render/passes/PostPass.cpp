// SPDX-License-Identifier: MIT
#include "render/passes/PostPass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

PostPass::PostPass(VulkanDevice& device, PipelineCache& pipelines, FrameResources& frame)
    : mDevice(device), mPipelines(pipelines), mFrame(frame) {
    const std::vector<BindingDesc> bindings{
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    mPool = createDescriptorPool(device, bindings, 1, "penumbra.post.pool");
    mSet = allocateSet(device, mPool, frame.postSetLayout(), "penumbra.post.set");
    mSampler = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.sampler.post");
}

PostPass::~PostPass() {
    vkDestroySampler(mDevice.device(), mSampler, nullptr);
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
}

void PostPass::setInput(const GpuImage& hdr) { writeImage(mDevice, mSet, 0, hdr.view, mSampler); }

void PostPass::record(VkCommandBuffer cmd, const FrameTarget& target, const PostSettings& settings) {
    const bool grading = settings.hueShiftDeg != 0.0f || settings.saturation != 1.0f || settings.value != 1.0f;
    const std::vector<uint32_t> spec{uint32_t(std::clamp(settings.toneMapper, 0, 4)), grading ? 1u : 0u,
                                     settings.nanView ? 1u : 0u};
    std::string variant = std::to_string(int(target.format));
    for (uint32_t v : spec) variant += "," + std::to_string(v);
    auto found = std::find_if(mVariants.begin(), mVariants.end(), [&](const auto& e) { return e.first == variant; });
    if (found == mVariants.end()) {
        PipelineKey key{.vertexShader = "fullscreen.vert",
                        .fragmentShader = "post.frag",
                        .vertexInput = VertexInput::None,
                        .cullMode = VK_CULL_MODE_NONE,
                        .depthTest = false,
                        .depthWrite = false,
                        .colorFormats = {target.format},
                        .layout = mFrame.postLayout(),
                        .specialization = spec,
                        .name = "pipeline.post"};
        found = mVariants.insert(mVariants.end(), {variant, mPipelines.acquireBuiltIn(key)});
    }
    transitionImage(cmd, target.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = target.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE};
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, target.extent},
                       .layerCount = 1,
                       .colorAttachmentCount = 1,
                       .pColorAttachments = &color};
    vkCmdBeginRendering(cmd, &ri);
    setFullViewport(cmd, target.extent);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipelines.get(found->second));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mFrame.postLayout(), 0, 1, &mSet, 0, nullptr);
    gpu::PostPush push{};
    push.params = {std::exp2(settings.exposureEv), float(settings.toneMapper), settings.whitePoint,
                   settings.nanView ? 1.0f : 0.0f};
    push.grading = {settings.hueShiftDeg / 360.0f, settings.saturation, settings.value, grading ? 1.0f : 0.0f};
    vkCmdPushConstants(cmd, mFrame.postLayout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

} // namespace penumbra
