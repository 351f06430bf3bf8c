// SPDX-License-Identifier: MIT
#include "render/passes/ScenePass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/SceneTargets.h"
#include "render/passes/MaterialDrawer.h"
#include "render/vulkan/Pipelines.h"

#include <algorithm>
#include <vector>

namespace penumbra {

ScenePass::ScenePass(PipelineCache& pipelines, FrameResources& frame) : mPipelines(pipelines), mFrame(frame) {
    PipelineKey sky{.vertexShader = "sky.vert",
                    .fragmentShader = "sky.frag",
                    .vertexInput = VertexInput::None,
                    .cullMode = VK_CULL_MODE_NONE,
                    .depthTest = true,
                    .depthWrite = false,
                    .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                    .colorFormats = {SceneTargets::kHdrFormat},
                    .depthFormat = SceneTargets::kDepthFormat,
                    .layout = frame.sceneLayout(),
                    .name = "pipeline.sky"};
    mSkyPipeline[0] = pipelines.acquireBuiltIn(sky);
    sky.specialization = {1u};
    sky.name = "pipeline.sky.shadowMapView";
    mSkyPipeline[1] = pipelines.acquireBuiltIn(sky);
    sky.specialization = sceneSpecialization({.sunLit = 0}, 0); // constant 6 (kSunLit) off
    sky.name = "pipeline.sky.sunBelowHorizon";
    mSkyPipeline[2] = pipelines.acquireBuiltIn(sky);
    sky.specialization = sceneSpecialization({.physicalSky = 1}, 0); // constant 9 (kPhysicalSky) on
    sky.name = "pipeline.sky.physical";
    mSkyPipeline[3] = pipelines.acquireBuiltIn(sky);
}

void ScenePass::record(VkCommandBuffer cmd, const SceneView& view, const RenderSettings& settings,
                       const ScenePassInput& input, SceneTargets& targets, ResourceManager& resources,
                       VkDescriptorSet frameSet, DrawSubmission& submission) {
    constexpr VkPipelineStageFlags2 kDepthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    constexpr VkAccessFlags2 kDepthAccess =
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    if (!input.colorWritten)
        transitionImage(cmd, targets.hdr(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    if (input.depthWritten)
        transitionImage(cmd, targets.depth(), VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | kDepthStages, 0,
                        kDepthStages, kDepthAccess);
    else
        transitionImage(cmd, targets.depth(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                        kDepthStages | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0, kDepthStages, kDepthAccess);
    const VkExtent2D extent = targets.extent();
    // The sky covers every pixel that opaque geometry leaves at the far plane, so with the sky on
    // nothing of the old contents shows and the clear (a full-target write) is skipped.
    const VkAttachmentLoadOp colorLoadOp = input.colorWritten ? VK_ATTACHMENT_LOAD_OP_LOAD
                                           : settings.sky.enabled ? VK_ATTACHMENT_LOAD_OP_DONT_CARE
                                                                  : VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = targets.hdr().view,
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .loadOp = colorLoadOp,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 1.0f}}}};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = targets.depth().view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = input.depthWritten ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, extent},
                       .layerCount = 1,
                       .colorAttachmentCount = 1,
                       .pColorAttachments = &color,
                       .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &ri);
    setFullViewport(cmd, extent);
    const VkPipelineLayout layout = mFrame.sceneLayout();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frameSet, 0, nullptr);

    MaterialDrawer drawer(cmd, resources, mPipelines, layout, submission);
    // Opaque geometry, then the sky behind it, then blended surfaces back to front over both.
    // Opaque draws of one mesh and material merge wherever they are in the list (the depth test
    // orders them; only fragments of exactly equal depth could resolve differently); blended
    // ones only where they follow each other in the back-to-front order.
    std::vector<const DrawItem*> opaque, transparent;
    for (const DrawItem& d : view.draws) {
        const GpuMaterial* m = resources.material(d.material);
        if (!m) continue;
        if (m->desc.blend == BlendMode::Alpha) transparent.push_back(&d);
        else if (!m->deferrable || !input.skipDeferrable) opaque.push_back(&d);
    }
    drawer.drawAll(opaque, true, input.opaque, input.other);
    if (settings.sky.enabled) {
        const bool shadowMapView = settings.debugView == int(DebugView::ShadowMap);
        const bool physical = settings.sky.model == int(SkyModel::Physical);
        const uint32_t variant = shadowMapView ? 1 : physical ? 3 : view.sunIntensity > 0.0f ? 0 : 2;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipelines.get(mSkyPipeline[variant]));
        drawer.invalidate();
        vkCmdDraw(cmd, 3, 1, 0, 0);
        submission.drawCalls++;
    }
    auto distance = [&](const DrawItem* d) { return glm::length(glm::vec3(d->world[3]) - view.cameraPosition); };
    std::sort(transparent.begin(), transparent.end(),
              [&](const DrawItem* a, const DrawItem* b) { return distance(a) > distance(b); });
    drawer.drawAll(transparent, false, input.other, input.other);
    vkCmdEndRendering(cmd);
    transitionImage(cmd, targets.hdr(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

} // namespace penumbra
