// SPDX-License-Identifier: MIT
#include "render/vulkan/FrameLoop.h"

#include "render/vulkan/Swapchain.h"
#include "render/vulkan/VulkanDevice.h"

#include <string>

namespace penumbra {

namespace {
// In the order vkGetQueryPoolResults returns them (collectCounters).
constexpr VkQueryPipelineStatisticFlags kCounterBits =
    VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT | VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
} // namespace

FrameLoop::FrameLoop(VulkanDevice& device, GpuResources& resources, Swapchain* swapchain, VkExtent2D headlessExtent,
                     std::function<VkExtent2D()> framebufferSize)
    : mDevice(device), mResources(resources), mSwapchain(swapchain), mFramebufferSize(std::move(framebufferSize)) {
    mPassMs.fill(-1.0);
    VkDevice dev = device.device();
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        FrameData& f = mFrames[i];
        const std::string n = "penumbra.frame" + std::to_string(i);
        VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                     .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                     .queueFamilyIndex = device.queueFamily()};
        VK_CHECK(vkCreateCommandPool(dev, &pool, nullptr, &f.pool));
        VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                       .commandPool = f.pool,
                                       .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                       .commandBufferCount = 1};
        VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &f.cmd));
        VkFenceCreateInfo fi{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO, .flags = VK_FENCE_CREATE_SIGNALED_BIT};
        VK_CHECK(vkCreateFence(dev, &fi, nullptr, &f.fence));
        VkSemaphoreCreateInfo si{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(dev, &si, nullptr, &f.acquired));
        if (device.timestampsSupported()) {
            VkQueryPoolCreateInfo qi{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                     .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                     .queryCount = 2 * kMaxTimedPasses};
            VK_CHECK(vkCreateQueryPool(dev, &qi, nullptr, &f.queries));
            device.setName(f.queries, VK_OBJECT_TYPE_QUERY_POOL, n + ".timestamps");
        }
        if (device.pipelineStatisticsSupported()) {
            VkQueryPoolCreateInfo qi{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                     .queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS,
                                     .queryCount = kMaxTimedPasses,
                                     .pipelineStatistics = kCounterBits};
            VK_CHECK(vkCreateQueryPool(dev, &qi, nullptr, &f.counters));
            device.setName(f.counters, VK_OBJECT_TYPE_QUERY_POOL, n + ".counters");
        }
        device.setName(f.pool, VK_OBJECT_TYPE_COMMAND_POOL, n + ".pool");
        device.setName(f.cmd, VK_OBJECT_TYPE_COMMAND_BUFFER, n + ".cmd");
        device.setName(f.fence, VK_OBJECT_TYPE_FENCE, n + ".fence");
        device.setName(f.acquired, VK_OBJECT_TYPE_SEMAPHORE, n + ".acquired");
    }
    if (!mSwapchain) createOffscreen(headlessExtent);
}

FrameLoop::~FrameLoop() {
    waitIdle();
    VkDevice dev = mDevice.device();
    for (FrameData& f : mFrames) {
        mResources.destroyNow(f.offscreen);
        if (f.queries) vkDestroyQueryPool(dev, f.queries, nullptr);
        if (f.counters) vkDestroyQueryPool(dev, f.counters, nullptr);
        vkDestroySemaphore(dev, f.acquired, nullptr);
        vkDestroyFence(dev, f.fence, nullptr);
        vkDestroyCommandPool(dev, f.pool, nullptr);
    }
}

void FrameLoop::createOffscreen(VkExtent2D extent) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        FrameData& f = mFrames[i];
        if (f.offscreen.image) f.graveyard.images.push_back(f.offscreen);
        ImageDesc desc{.extent = extent,
                       .format = VK_FORMAT_R8G8B8A8_SRGB,
                       .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
        f.offscreen = mResources.createImage(desc, "penumbra.frame" + std::to_string(i) + ".offscreenTarget");
    }
    mTargetGeneration++;
}

void FrameLoop::resizeHeadless(VkExtent2D extent) {
    if (mSwapchain) return;
    waitIdle();
    createOffscreen(extent);
}

VkExtent2D FrameLoop::targetExtent() const {
    return mSwapchain ? mSwapchain->extent() : mFrames[0].offscreen.desc.extent;
}

VkFormat FrameLoop::targetFormat() const {
    return mSwapchain ? mSwapchain->format() : VK_FORMAT_R8G8B8A8_SRGB;
}

bool FrameLoop::rebuildSwapchain() {
    if (!mSwapchain->recreate(mFramebufferSize())) return false;
    mSwapchainStale = false;
    mTargetGeneration++;
    return true;
}

void FrameLoop::requestCounters() { mCountNext = mDevice.pipelineStatisticsSupported(); }

void FrameLoop::collectCounters(FrameData& f) {
    if (!f.counting) return;
    f.counting = false;
    mPassCounters = {};
    for (uint32_t p = 0; p < kMaxTimedPasses; ++p) {
        if (!(f.passMask & (1u << p))) continue;
        uint64_t v[7] = {};
        const VkResult r = vkGetQueryPoolResults(mDevice.device(), f.counters, p, 1, sizeof(v), v, sizeof(v),
                                                 VK_QUERY_RESULT_64_BIT);
        if (r != VK_SUCCESS) continue;
        // Results come in the order of the VkQueryPipelineStatisticFlagBits set in kCounterBits.
        mPassCounters[p] = {.vertices = v[0], .primitives = v[1], .vertexShaderInvocations = v[2],
                            .clippingInvocations = v[3], .clippingPrimitives = v[4],
                            .fragmentShaderInvocations = v[5], .computeShaderInvocations = v[6], .valid = true};
    }
}

void FrameLoop::collectTimestamps(FrameData& f) {
    if (!f.queries || !f.submitted || f.passMask == 0) return;
    uint64_t ticks[2 * kMaxTimedPasses] = {};
    VkResult r = vkGetQueryPoolResults(mDevice.device(), f.queries, 0, 2 * kMaxTimedPasses, sizeof(ticks), ticks,
                                       sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    // Passes not recorded this frame leave their queries unavailable (VK_NOT_READY); only the
    // masked ones are read.
    if (r != VK_SUCCESS && r != VK_NOT_READY) VK_CHECK(r);
    for (uint32_t p = 0; p < kMaxTimedPasses; ++p) {
        if (!(f.passMask & (1u << p))) {
            mPassMs[p] = -1.0;
            continue;
        }
        mPassMs[p] = static_cast<double>(ticks[2 * p + 1] - ticks[2 * p]) * mDevice.timestampPeriodNs() * 1e-6;
    }
}

std::optional<Frame> FrameLoop::begin() {
    FrameData& f = mFrames[mCurrent];
    VK_CHECK(vkWaitForFences(mDevice.device(), 1, &f.fence, VK_TRUE, UINT64_MAX));
    collectTimestamps(f);
    f.graveyard.flush(mDevice.device(), mResources.allocator());

    Frame frame;
    frame.index = mCurrent;
    frame.number = mFrameNumber;
    if (mSwapchain) {
        if (mSwapchainStale && !rebuildSwapchain()) return std::nullopt;
        uint32_t image = 0;
        VkResult r = vkAcquireNextImageKHR(mDevice.device(), mSwapchain->handle(), UINT64_MAX, f.acquired,
                                           VK_NULL_HANDLE, &image);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) {
            rebuildSwapchain();
            return std::nullopt;
        }
        if (r == VK_SUBOPTIMAL_KHR) mSwapchainStale = true;
        else VK_CHECK(r);
        frame.target = {mSwapchain->image(image), mSwapchain->view(image), mSwapchain->format(), mSwapchain->extent(),
                        image, mTargetGeneration};
    } else {
        frame.target = {f.offscreen.image, f.offscreen.view, f.offscreen.desc.format, f.offscreen.desc.extent,
                        UINT32_MAX, mTargetGeneration};
    }
    VK_CHECK(vkResetFences(mDevice.device(), 1, &f.fence));
    VK_CHECK(vkResetCommandPool(mDevice.device(), f.pool, 0));
    frame.cmd = f.cmd;
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(f.cmd, &bi));
    f.passMask = 0;
    if (f.queries) vkCmdResetQueryPool(f.cmd, f.queries, 0, 2 * kMaxTimedPasses);
    f.counting = mCountNext && f.counters;
    mCountNext = false;
    if (f.counting) vkCmdResetQueryPool(f.cmd, f.counters, 0, kMaxTimedPasses);
    mInFrame = true;
    return frame;
}

void FrameLoop::beginPass(const Frame& frame, uint32_t pass) {
    FrameData& f = mFrames[frame.index];
    if (pass >= kMaxTimedPasses) return;
    if (f.counting) vkCmdBeginQuery(frame.cmd, f.counters, pass, 0);
    if (f.queries) vkCmdWriteTimestamp2(frame.cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, f.queries, 2 * pass);
}

void FrameLoop::endPass(const Frame& frame, uint32_t pass) {
    FrameData& f = mFrames[frame.index];
    if (pass >= kMaxTimedPasses) return;
    if (f.counting) vkCmdEndQuery(frame.cmd, f.counters, pass);
    // The mask also tells collectCounters which passes ran, on devices without timestamps too.
    f.passMask |= 1u << pass;
    if (f.queries) vkCmdWriteTimestamp2(frame.cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, f.queries, 2 * pass + 1);
}

void FrameLoop::end(Frame& frame, bool waitForCompletion) {
    FrameData& f = mFrames[frame.index];
    VK_CHECK(vkEndCommandBuffer(f.cmd));
    VkCommandBufferSubmitInfo cbi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = f.cmd};
    VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                               .semaphore = f.acquired,
                               .stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT};
    VkSemaphoreSubmitInfo signal{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                 .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    VkSubmitInfo2 si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cbi};
    if (mSwapchain) {
        signal.semaphore = mSwapchain->renderFinished(frame.target.swapchainIndex);
        si.waitSemaphoreInfoCount = 1;
        si.pWaitSemaphoreInfos = &wait;
        si.signalSemaphoreInfoCount = 1;
        si.pSignalSemaphoreInfos = &signal;
    }
    VK_CHECK(vkQueueSubmit2(mDevice.queue(), 1, &si, f.fence));
    f.submitted = true;
    if (mSwapchain) {
        VkSwapchainKHR sc = mSwapchain->handle();
        VkPresentInfoKHR pi{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                            .waitSemaphoreCount = 1,
                            .pWaitSemaphores = &signal.semaphore,
                            .swapchainCount = 1,
                            .pSwapchains = &sc,
                            .pImageIndices = &frame.target.swapchainIndex};
        VkResult r = vkQueuePresentKHR(mDevice.queue(), &pi);
        if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) mSwapchainStale = true;
        else VK_CHECK(r);
    }
    if (waitForCompletion) {
        VK_CHECK(vkWaitForFences(mDevice.device(), 1, &f.fence, VK_TRUE, UINT64_MAX));
        collectTimestamps(f);
        collectCounters(f);
        f.passMask = 0;
    }
    mCurrent = (mCurrent + 1) % kFramesInFlight;
    mFrameNumber++;
    mInFrame = false;
}

void FrameLoop::waitIdle() {
    VK_CHECK(vkDeviceWaitIdle(mDevice.device()));
    for (FrameData& f : mFrames) f.graveyard.flush(mDevice.device(), mResources.allocator());
}

} // namespace penumbra
