// SPDX-License-Identifier: MIT
#include "render/vulkan/Swapchain.h"

#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <string>

namespace penumbra {

Swapchain::Swapchain(VulkanDevice& device, VkExtent2D framebufferSize, bool vsync) : mDevice(device), mVsync(vsync) {
    recreate(framebufferSize);
}

Swapchain::~Swapchain() {
    destroyViews();
    if (mSwapchain) vkDestroySwapchainKHR(mDevice.device(), mSwapchain, nullptr);
}

void Swapchain::destroyViews() {
    for (VkImageView v : mViews) vkDestroyImageView(mDevice.device(), v, nullptr);
    for (VkSemaphore s : mRenderFinished) vkDestroySemaphore(mDevice.device(), s, nullptr);
    mViews.clear();
    mRenderFinished.clear();
}

bool Swapchain::recreate(VkExtent2D framebufferSize) {
    VkPhysicalDevice pd = mDevice.physical();
    VkSurfaceKHR surface = mDevice.surface();
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {
        extent.width = std::clamp(framebufferSize.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(framebufferSize.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0) return false;

    uint32_t formatCount = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &formatCount, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(formatCount);
    vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &formatCount, formats.data());
    VkSurfaceFormatKHR chosen = formats.at(0);
    for (const auto& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            chosen = f;
            break;
        }

    uint32_t modeCount = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, nullptr);
    std::vector<VkPresentModeKHR> modes(modeCount);
    vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, modes.data());
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    if (!mVsync) {
        for (VkPresentModeKHR m : modes)
            if (m == VK_PRESENT_MODE_MAILBOX_KHR || m == VK_PRESENT_MODE_IMMEDIATE_KHR) mode = m;
    }

    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

    vkDeviceWaitIdle(mDevice.device());
    VkSwapchainKHR old = mSwapchain;
    VkSwapchainCreateInfoKHR ci{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                .surface = surface,
                                .minImageCount = imageCount,
                                .imageFormat = chosen.format,
                                .imageColorSpace = chosen.colorSpace,
                                .imageExtent = extent,
                                .imageArrayLayers = 1,
                                .imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                .preTransform = caps.currentTransform,
                                .compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR,
                                .presentMode = mode,
                                .clipped = VK_TRUE,
                                .oldSwapchain = old};
    VK_CHECK(vkCreateSwapchainKHR(mDevice.device(), &ci, nullptr, &mSwapchain));
    destroyViews();
    if (old) vkDestroySwapchainKHR(mDevice.device(), old, nullptr);
    mFormat = chosen.format;
    mExtent = extent;
    mGeneration++;

    uint32_t count = 0;
    vkGetSwapchainImagesKHR(mDevice.device(), mSwapchain, &count, nullptr);
    mImages.resize(count);
    vkGetSwapchainImagesKHR(mDevice.device(), mSwapchain, &count, mImages.data());
    mDevice.setName(mSwapchain, VK_OBJECT_TYPE_SWAPCHAIN_KHR, "penumbra.swapchain");
    for (uint32_t i = 0; i < count; ++i) {
        VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                 .image = mImages[i],
                                 .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                 .format = mFormat,
                                 .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        VkImageView view;
        VK_CHECK(vkCreateImageView(mDevice.device(), &vi, nullptr, &view));
        mViews.push_back(view);
        VkSemaphoreCreateInfo si{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore sem;
        VK_CHECK(vkCreateSemaphore(mDevice.device(), &si, nullptr, &sem));
        mRenderFinished.push_back(sem);
        const std::string n = "penumbra.swapchain.image" + std::to_string(i);
        mDevice.setName(mImages[i], VK_OBJECT_TYPE_IMAGE, n);
        mDevice.setName(view, VK_OBJECT_TYPE_IMAGE_VIEW, n + ".view");
        mDevice.setName(sem, VK_OBJECT_TYPE_SEMAPHORE, n + ".renderFinished");
    }
    mDevice.log().info("vulkan", "swapchain " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                                     ", " + std::to_string(count) + " images");
    return true;
}

} // namespace penumbra
