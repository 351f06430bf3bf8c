// SPDX-License-Identifier: MIT
#include "render/passes/DeferredLightingPass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/SceneTargets.h"
#include "render/vulkan/Pipelines.h"

#include "interop.h"

namespace penumbra {

bool DeferredLightingPass::record(VkCommandBuffer cmd, const SceneConstants& c, bool fragment, VkDescriptorSet frameSet,
                                  SceneTargets& targets) {
    const std::vector<uint32_t> spec = sceneSpecialization(c, 0u);
    const PipelineKey key = fragment ? PipelineKey{.vertexShader = "fullscreen.vert",
                                                   .fragmentShader = "deferred.frag",
                                                   .vertexInput = VertexInput::None,
                                                   .cullMode = VK_CULL_MODE_NONE,
                                                   // The triangle lies at depth 1: only pixels the
                                                   // G-buffer covered pass (lavapipe then skips the
                                                   // sky's blocks; the sky pass fills them).
                                                   .depthTest = true,
                                                   .depthWrite = false,
                                                   .depthCompare = VK_COMPARE_OP_GREATER,
                                                   .colorFormats = {SceneTargets::kHdrFormat},
                                                   .depthFormat = SceneTargets::kDepthFormat,
                                                   .layout = mFrame.computeLayout(),
                                                   .specialization = spec,
                                                   .name = "pipeline.deferredLighting.fragment"}
                                     : PipelineKey{.computeShader = "deferred.comp",
                                                   .layout = mFrame.computeLayout(),
                                                   .specialization = spec,
                                                   .name = "pipeline.deferredLighting"};
    auto pipeline = mPipelines.acquire(key);
    if (!pipeline) return false;
    const VkPipelineBindPoint point = fragment ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
    const VkDescriptorSet sets[2] = {frameSet, targets.computeSet()};
    vkCmdBindDescriptorSets(cmd, point, mFrame.computeLayout(), 0, 2, sets, 0, nullptr);
    if (fragment) recordFragment(cmd, mPipelines.get(*pipeline), targets);
    else recordCompute(cmd, mPipelines.get(*pipeline), targets);
    return true;
}

void DeferredLightingPass::recordCompute(VkCommandBuffer cmd, VkPipeline pipeline, SceneTargets& targets) {
    const GpuImage& hdr = targets.hdr();
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    const VkExtent2D e = targets.extent();
    vkCmdDispatch(cmd, (e.width + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE,
                  (e.height + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE, 1);
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void DeferredLightingPass::recordFragment(VkCommandBuffer cmd, VkPipeline pipeline, SceneTargets& targets) {
    const GpuImage& hdr = targets.hdr();
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = hdr.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    // Pixels nothing was drawn on are 0, as the compute variant writes
                                    // them (the sky pass, when on, paints them).
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 0.0f}}}};
    // Read-only depth, also sampled by the shader (the layout the G-buffer pass left it in).
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = targets.depth().view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_NONE};
    const VkExtent2D e = targets.extent();
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, e},
                       .layerCount = 1,
                       .colorAttachmentCount = 1,
                       .pColorAttachments = &color,
                       .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &ri);
    setFullViewport(cmd, e);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

} // namespace penumbra
