// SPDX-License-Identifier: MIT
#include "render/passes/GeometryPass.h"

#include "render/FrameResources.h"
#include "render/SceneTargets.h"
#include "render/passes/MaterialDrawer.h"
#include "render/vulkan/Pipelines.h"

#include <vector>

namespace penumbra {

void GeometryPass::record(VkCommandBuffer cmd, MaterialPass pass, const SceneConstants& base, const SceneView& view,
                          SceneTargets& targets, ResourceManager& resources, VkDescriptorSet frameSet,
                          DrawSubmission& submission) {
    const bool gbuffer = pass == MaterialPass::GBuffer;
    // The light passes that read depth and the G-buffer: compute, or deferred.frag.
    constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    constexpr VkPipelineStageFlags2 kDepthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    transitionImage(cmd, targets.depth(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    kDepthStages | kReaders, 0, kDepthStages,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    std::vector<VkRenderingAttachmentInfo> colors;
    if (gbuffer) {
        for (int i = 0; i < kGBufferTargets; ++i) {
            transitionImage(cmd, targets.gbuffer(i), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            kReaders, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
            colors.push_back({.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                              .imageView = targets.gbuffer(i).view,
                              .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                              .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                              .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                              .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 0.0f}}}});
        }
    }
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = targets.depth().view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};
    const VkExtent2D extent = targets.extent();
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, extent},
                       .layerCount = 1,
                       .colorAttachmentCount = static_cast<uint32_t>(colors.size()),
                       .pColorAttachments = colors.data(),
                       .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &ri);
    setFullViewport(cmd, extent);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mFrame.sceneLayout(), 0, 1, &frameSet, 0, nullptr);
    SceneConstants constants = base;
    constants.pass = pass;
    MaterialDrawer drawer(cmd, resources, mPipelines, mFrame.sceneLayout(), submission);
    std::vector<const DrawItem*> items;
    for (const DrawItem& d : view.draws) {
        const GpuMaterial* m = resources.material(d.material);
        if (m && m->deferrable) items.push_back(&d);
    }
    drawer.drawAll(items, true, constants, constants);
    vkCmdEndRendering(cmd);
    transitionImage(cmd, targets.depth(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kReaders | kDepthStages,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    if (gbuffer)
        for (int i = 0; i < kGBufferTargets; ++i)
            transitionImage(cmd, targets.gbuffer(i), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

} // namespace penumbra
