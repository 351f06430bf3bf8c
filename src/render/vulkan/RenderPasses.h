// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <string>

namespace penumbra {

class VulkanDevice;

// A single-subpass colour render pass that loads and keeps the target in
// COLOR_ATTACHMENT_OPTIMAL (for ImGui 1.86, which cannot use dynamic rendering).
VkRenderPass createOverlayRenderPass(VulkanDevice& device, VkFormat format);
VkFramebuffer createFramebuffer(VulkanDevice& device, VkRenderPass pass, VkImageView view, VkExtent2D extent,
                                const std::string& name);
VkDescriptorPool createImGuiDescriptorPool(VulkanDevice& device);

} // namespace penumbra
