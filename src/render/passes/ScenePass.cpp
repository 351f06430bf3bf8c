// SPDX-License-Identifier: MIT
#include "render/passes/ScenePass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/ResourceManager.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>
#include <vector>

namespace penumbra {

ScenePass::ScenePass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame,
                     VkExtent2D extent)
    : mDevice(device), mResources(resources), mPipelines(pipelines), mFrame(frame) {
    PipelineKey sky{.vertexShader = "sky.vert",
                    .fragmentShader = "sky.frag",
                    .vertexInput = VertexInput::None,
                    .cullMode = VK_CULL_MODE_NONE,
                    .depthTest = true,
                    .depthWrite = false,
                    .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                    .colorFormats = {kHdrFormat},
                    .depthFormat = kDepthFormat,
                    .layout = frame.sceneLayout(),
                    .name = "pipeline.sky"};
    mSkyPipeline = pipelines.acquireBuiltIn(sky);
    createTargets(extent);
}

ScenePass::~ScenePass() {
    mResources.destroyNow(mHdr);
    mResources.destroyNow(mDepth);
}

void ScenePass::createTargets(VkExtent2D extent) {
    mHdr = mResources.createImage(
        {.extent = extent,
         .format = kHdrFormat,
         .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
        "penumbra.scene.hdr");
    mDepth = mResources.createImage({.extent = extent,
                                     .format = kDepthFormat,
                                     .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                                    "penumbra.scene.depth");
}

void ScenePass::resize(VkExtent2D extent) {
    if (extent.width == mHdr.desc.extent.width && extent.height == mHdr.desc.extent.height) return;
    mResources.destroyNow(mHdr);
    mResources.destroyNow(mDepth);
    createTargets(extent);
}

void ScenePass::record(VkCommandBuffer cmd, const SceneView& view, const RenderSettings& settings, bool shadowsOn,
                       ResourceManager& resources, VkDescriptorSet frameSet, uint64_t& drawCalls) {
    const SceneConstants constants{.debugView = uint32_t(std::clamp(settings.debugView, 0, 6)),
                                   .pcfRadius = uint32_t(std::clamp(settings.shadow.pcfRadius, 0, 3)),
                                   .shadows = shadowsOn ? 1u : 0u};
    transitionImage(cmd, mHdr, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    transitionImage(cmd, mDepth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, 0,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    const VkExtent2D extent = mHdr.desc.extent;
    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = mHdr.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 1.0f}}}};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = mDepth.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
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

    VkPipeline bound = VK_NULL_HANDLE;
    auto draw = [&](const DrawItem& d) {
        const GpuMesh* mesh = resources.mesh(d.mesh);
        const GpuMaterial* material = resources.material(d.material);
        if (!mesh || !material) return;
        // A material whose texture was destroyed would sample a dead image: skip it.
        if (material->desc.albedoTexture && !resources.texture(material->desc.albedoTexture)) return;
        auto variant = resources.pipelineFor(d.material, constants);
        if (!variant) return;
        VkPipeline pipeline = mPipelines.get(*variant);
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &material->set, 0, nullptr);
        const MaterialDesc& m = material->desc;
        gpu::DrawPush push{};
        push.model = d.world;
        push.baseColor = m.baseColor;
        push.material = {m.specularStrength, m.shininess, m.albedoTexture ? 1.0f : 0.0f, m.emissive};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                           &push);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &mesh->vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, mesh->indexCount, 1, 0, 0, 0);
        drawCalls++;
    };
    auto blended = [&](const DrawItem& d) {
        const GpuMaterial* m = resources.material(d.material);
        return m && m->desc.blend == BlendMode::Alpha;
    };
    // Opaque geometry, then the sky behind it, then blended surfaces back to front over both.
    std::vector<const DrawItem*> transparent;
    for (const DrawItem& d : view.draws) {
        if (blended(d)) transparent.push_back(&d);
        else draw(d);
    }
    if (settings.sky.enabled) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipelines.get(mSkyPipeline));
        bound = VK_NULL_HANDLE;
        vkCmdDraw(cmd, 3, 1, 0, 0);
        drawCalls++;
    }
    auto distance = [&](const DrawItem* d) { return glm::length(glm::vec3(d->world[3]) - view.cameraPosition); };
    std::sort(transparent.begin(), transparent.end(),
              [&](const DrawItem* a, const DrawItem* b) { return distance(a) > distance(b); });
    for (const DrawItem* d : transparent) draw(*d);
    vkCmdEndRendering(cmd);
    transitionImage(cmd, mHdr, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

} // namespace penumbra
