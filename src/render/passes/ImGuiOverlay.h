// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/FrameLoop.h"

#include <unordered_map>

namespace penumbra {

class GpuResources;
class VulkanDevice;

// Draws ImGui's current draw data over the frame target (ImGui 1.86's Vulkan backend needs a
// VkRenderPass, so this pass alone uses one). The ImGui context belongs to the caller, who
// builds the UI between ImGui::NewFrame() and ImGui::Render() before renderFrame().
class ImGuiOverlay {
public:
    ImGuiOverlay(VulkanDevice& device, GpuResources& resources, VkFormat targetFormat);
    ~ImGuiOverlay();
    ImGuiOverlay(const ImGuiOverlay&) = delete;
    ImGuiOverlay& operator=(const ImGuiOverlay&) = delete;

    // Expects the target in COLOR_ATTACHMENT_OPTIMAL and leaves it there.
    void record(VkCommandBuffer cmd, const FrameTarget& target);

private:
    void dropFramebuffers();

    VulkanDevice& mDevice;
    VkFormat mFormat;
    VkRenderPass mRenderPass = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    std::unordered_map<VkImageView, VkFramebuffer> mFramebuffers;
    uint64_t mTargetGeneration = 0;
};

} // namespace penumbra
