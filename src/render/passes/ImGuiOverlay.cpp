// SPDX-License-Identifier: MIT
#include "render/passes/ImGuiOverlay.h"

#include "render/vulkan/GpuResources.h"
#include "render/vulkan/RenderPasses.h"
#include "render/vulkan/VulkanDevice.h"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

namespace penumbra {
namespace {
void checkImGuiResult(VkResult r) { VK_CHECK(r); }
} // namespace

ImGuiOverlay::ImGuiOverlay(VulkanDevice& device, GpuResources& resources, VkFormat targetFormat)
    : mDevice(device), mFormat(targetFormat) {
    mRenderPass = createOverlayRenderPass(device, targetFormat);
    mPool = createImGuiDescriptorPool(device);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = device.instance();
    info.PhysicalDevice = device.physical();
    info.Device = device.device();
    info.QueueFamily = device.queueFamily();
    info.Queue = device.queue();
    info.DescriptorPool = mPool;
    info.MinImageCount = kFramesInFlight;
    info.ImageCount = kFramesInFlight;
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = &checkImGuiResult;
    ImGui_ImplVulkan_Init(&info, mRenderPass);
    resources.immediateSubmit([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

ImGuiOverlay::~ImGuiOverlay() {
    dropFramebuffers();
    ImGui_ImplVulkan_Shutdown();
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    vkDestroyRenderPass(mDevice.device(), mRenderPass, nullptr);
}

void ImGuiOverlay::dropFramebuffers() {
    for (auto& [view, fb] : mFramebuffers) vkDestroyFramebuffer(mDevice.device(), fb, nullptr);
    mFramebuffers.clear();
}

void ImGuiOverlay::record(VkCommandBuffer cmd, const FrameTarget& target) {
    ImDrawData* data = ImGui::GetDrawData();
    if (!data || data->CmdListsCount == 0) return;
    if (target.generation != mTargetGeneration) {
        // Targets were rebuilt after a device-idle wait, so the old framebuffers are unused.
        dropFramebuffers();
        mTargetGeneration = target.generation;
    }
    VkFramebuffer& fb = mFramebuffers[target.view];
    if (!fb) fb = createFramebuffer(mDevice, mRenderPass, target.view, target.extent, "penumbra.overlay.framebuffer");
    VkRenderPassBeginInfo bi{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                             .renderPass = mRenderPass,
                             .framebuffer = fb,
                             .renderArea = {{0, 0}, target.extent}};
    vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(data, cmd);
    vkCmdEndRenderPass(cmd);
}

} // namespace penumbra
