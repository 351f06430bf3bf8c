// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <vector>

namespace penumbra {

class VulkanDevice;

// The window's swapchain. Images are created with TRANSFER_SRC so screenshots can copy them.
// recreate() is called on resize and on OUT_OF_DATE / SUBOPTIMAL; it waits for the device idle.
class Swapchain {
public:
    Swapchain(VulkanDevice& device, VkExtent2D framebufferSize, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // Returns false when the surface has zero size (minimised); keep the old swapchain then.
    bool recreate(VkExtent2D framebufferSize);

    VkSwapchainKHR handle() const { return mSwapchain; }
    VkFormat format() const { return mFormat; }
    VkExtent2D extent() const { return mExtent; }
    uint32_t imageCount() const { return static_cast<uint32_t>(mImages.size()); }
    VkImage image(uint32_t i) const { return mImages[i]; }
    VkImageView view(uint32_t i) const { return mViews[i]; }
    // Signalled by the frame's submit, waited on by present; one per image so a semaphore is
    // never reused while a present may still wait on it.
    VkSemaphore renderFinished(uint32_t i) const { return mRenderFinished[i]; }
    uint64_t generation() const { return mGeneration; }

private:
    void destroyViews();

    VulkanDevice& mDevice;
    bool mVsync;
    VkSwapchainKHR mSwapchain = VK_NULL_HANDLE;
    VkFormat mFormat = VK_FORMAT_UNDEFINED;
    VkExtent2D mExtent{};
    std::vector<VkImage> mImages;
    std::vector<VkImageView> mViews;
    std::vector<VkSemaphore> mRenderFinished;
    uint64_t mGeneration = 0;
};

} // namespace penumbra
