// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/PassCounters.h"
#include "render/vulkan/GpuResources.h"

#include <array>
#include <functional>
#include <optional>

namespace penumbra {

class Swapchain;
class VulkanDevice;

inline constexpr uint32_t kFramesInFlight = 2;
inline constexpr uint32_t kMaxTimedPasses = 8;

// The image the frame's last passes draw into: a swapchain image or a headless offscreen image.
struct FrameTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    uint32_t swapchainIndex = UINT32_MAX; // UINT32_MAX when headless
    uint64_t generation = 0;              // changes whenever the target images are recreated
};

struct Frame {
    uint32_t index = 0; // frame-in-flight slot
    uint64_t number = 0;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    FrameTarget target;
};

// Frames in flight: per-frame command buffer, fence, acquire semaphore, deletion list and GPU
// timestamp queries. The target is the swapchain (windowed) or an offscreen image per frame
// (headless); the same passes record into either. When begin() returns a frame, the target is
// in UNDEFINED layout; the caller leaves it in PRESENT_SRC (swapchain) or TRANSFER_SRC (headless).
class FrameLoop {
public:
    FrameLoop(VulkanDevice& device, GpuResources& resources, Swapchain* swapchain, VkExtent2D headlessExtent,
              std::function<VkExtent2D()> framebufferSize);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // nullopt when there is nothing to draw into (minimised window or a swapchain just rebuilt).
    std::optional<Frame> begin();
    // Submits (and presents). With waitForCompletion the call returns after the GPU finished.
    void end(Frame& frame, bool waitForCompletion);
    void waitIdle();

    // The deletion list whose flush follows the completion of every frame submitted so far (and
    // of the frame being recorded, if any). A fence signal covers all earlier submissions.
    Graveyard& graveyard() {
        return mFrames[mInFrame ? mCurrent : (mCurrent + kFramesInFlight - 1) % kFramesInFlight].graveyard;
    }
    void beginPass(const Frame& frame, uint32_t pass);
    void endPass(const Frame& frame, uint32_t pass);
    // GPU milliseconds per pass of the most recently completed frame (negative: not measured).
    const std::array<double, kMaxTimedPasses>& passMs() const { return mPassMs; }
    // The next begin()'s frame also counts, per timed pass, what the pipeline stages processed
    // (where the device has pipeline statistics); read them after a frame ended with a wait.
    void requestCounters();
    const std::array<PassCounters, kMaxTimedPasses>& passCounters() const { return mPassCounters; }
    VkExtent2D targetExtent() const;
    VkFormat targetFormat() const;
    void resizeHeadless(VkExtent2D extent);
    // Marks the swapchain stale (window resized); rebuilt at the next begin().
    void invalidateSwapchain() { mSwapchainStale = true; }
    uint64_t targetGeneration() const { return mTargetGeneration; }

private:
    struct FrameData {
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        VkSemaphore acquired = VK_NULL_HANDLE;
        VkQueryPool queries = VK_NULL_HANDLE;
        VkQueryPool counters = VK_NULL_HANDLE; // pipeline statistics, one query per pass
        uint32_t passMask = 0;
        bool counting = false;
        bool submitted = false;
        Graveyard graveyard;
        GpuImage offscreen;
    };
    void collectTimestamps(FrameData& f);
    void collectCounters(FrameData& f);
    void createOffscreen(VkExtent2D extent);
    bool rebuildSwapchain();

    VulkanDevice& mDevice;
    GpuResources& mResources;
    Swapchain* mSwapchain;
    std::function<VkExtent2D()> mFramebufferSize;
    std::array<FrameData, kFramesInFlight> mFrames;
    std::array<double, kMaxTimedPasses> mPassMs{};
    std::array<PassCounters, kMaxTimedPasses> mPassCounters{};
    bool mCountNext = false;
    uint32_t mCurrent = 0;
    uint64_t mFrameNumber = 0;
    uint64_t mTargetGeneration = 1;
    bool mSwapchainStale = false;
    bool mInFrame = false;
};

} // namespace penumbra
