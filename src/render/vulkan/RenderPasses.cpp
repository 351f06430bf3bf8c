// SPDX-License-Identifier: MIT
#include "render/vulkan/RenderPasses.h"

#include "render/vulkan/VulkanDevice.h"

namespace penumbra {

VkRenderPass createOverlayRenderPass(VulkanDevice& device, VkFormat format) {
    VkAttachmentDescription color{.format = format,
                                  .samples = VK_SAMPLE_COUNT_1_BIT,
                                  .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                  .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                  .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                  .initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                  .finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                 .colorAttachmentCount = 1,
                                 .pColorAttachments = &ref};
    VkSubpassDependency dep{.srcSubpass = VK_SUBPASS_EXTERNAL,
                            .dstSubpass = 0,
                            .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                            .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT,
                            .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    VkRenderPassCreateInfo ci{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                              .attachmentCount = 1,
                              .pAttachments = &color,
                              .subpassCount = 1,
                              .pSubpasses = &subpass,
                              .dependencyCount = 1,
                              .pDependencies = &dep};
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(device.device(), &ci, nullptr, &pass));
    device.setName(pass, VK_OBJECT_TYPE_RENDER_PASS, "penumbra.overlay.renderPass");
    return pass;
}

VkFramebuffer createFramebuffer(VulkanDevice& device, VkRenderPass pass, VkImageView view, VkExtent2D extent,
                                const std::string& name) {
    VkFramebufferCreateInfo ci{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                               .renderPass = pass,
                               .attachmentCount = 1,
                               .pAttachments = &view,
                               .width = extent.width,
                               .height = extent.height,
                               .layers = 1};
    VkFramebuffer fb;
    VK_CHECK(vkCreateFramebuffer(device.device(), &ci, nullptr, &fb));
    device.setName(fb, VK_OBJECT_TYPE_FRAMEBUFFER, name);
    return fb;
}

VkDescriptorPool createImGuiDescriptorPool(VulkanDevice& device) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
    VkDescriptorPoolCreateInfo ci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                  .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                  .maxSets = 16,
                                  .poolSizeCount = 1,
                                  .pPoolSizes = &size};
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device.device(), &ci, nullptr, &pool));
    device.setName(pool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, "penumbra.overlay.pool");
    return pool;
}

} // namespace penumbra
