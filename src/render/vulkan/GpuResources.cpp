// SPDX-License-Identifier: MIT
#include "render/vulkan/GpuResources.h"

#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <cstring>

namespace penumbra {

bool isDepthFormat(VkFormat format) {
    return format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

void Graveyard::flush(VkDevice device, MemoryAllocator& allocator) {
    for (GpuBuffer& b : buffers) {
        if (b.texelView) vkDestroyBufferView(device, b.texelView, nullptr);
        vkDestroyBuffer(device, b.buffer, nullptr);
        allocator.free(b.alloc);
    }
    for (GpuImage& i : images) {
        vkDestroyImageView(device, i.view, nullptr);
        vkDestroyImage(device, i.image, nullptr);
        allocator.free(i.alloc);
    }
    for (VkPipeline p : pipelines) vkDestroyPipeline(device, p, nullptr);
    for (VkSampler s : samplers) vkDestroySampler(device, s, nullptr);
    for (VkDescriptorPool p : descriptorPools) vkDestroyDescriptorPool(device, p, nullptr);
    buffers.clear();
    images.clear();
    pipelines.clear();
    samplers.clear();
    descriptorPools.clear();
}

GpuResources::GpuResources(VulkanDevice& device, MemoryAllocator& allocator) : mDevice(device), mAllocator(allocator) {
    VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                 .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                 .queueFamilyIndex = device.queueFamily()};
    VK_CHECK(vkCreateCommandPool(device.device(), &pool, nullptr, &mPool));
    device.setName(mPool, VK_OBJECT_TYPE_COMMAND_POOL, "penumbra.upload.pool");
    VkFenceCreateInfo fence{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(device.device(), &fence, nullptr, &mFence));
    device.setName(mFence, VK_OBJECT_TYPE_FENCE, "penumbra.upload.fence");
}

GpuResources::~GpuResources() {
    vkDestroyFence(mDevice.device(), mFence, nullptr);
    vkDestroyCommandPool(mDevice.device(), mPool, nullptr);
}

GpuBuffer GpuResources::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
                                     const std::string& name) {
    GpuBuffer out;
    out.size = size;
    VkBufferCreateInfo ci{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                          .size = size,
                          .usage = usage,
                          .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VK_CHECK(vkCreateBuffer(mDevice.device(), &ci, nullptr, &out.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(mDevice.device(), out.buffer, &req);
    out.alloc = mAllocator.allocate(req, memory, true);
    VK_CHECK(vkBindBufferMemory(mDevice.device(), out.buffer, out.alloc.memory, out.alloc.offset));
    mDevice.setName(out.buffer, VK_OBJECT_TYPE_BUFFER, name);
    return out;
}

void GpuResources::createTexelView(GpuBuffer& buffer, VkFormat format, const std::string& name) {
    const VkBufferViewCreateInfo ci{.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                                    .buffer = buffer.buffer,
                                    .format = format,
                                    .offset = 0,
                                    .range = VK_WHOLE_SIZE};
    VK_CHECK(vkCreateBufferView(mDevice.device(), &ci, nullptr, &buffer.texelView));
    mDevice.setName(buffer.texelView, VK_OBJECT_TYPE_BUFFER_VIEW, name);
}

GpuImage GpuResources::createImage(const ImageDesc& desc, const std::string& name) {
    GpuImage out;
    out.desc = desc;
    out.aspect = isDepthFormat(desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageCreateInfo ci{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                         .flags = desc.cube ? VkImageCreateFlags(VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) : VkImageCreateFlags(0),
                         .imageType = desc.depth > 1 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D,
                         .format = desc.format,
                         .extent = {desc.extent.width, desc.extent.height, std::max(desc.depth, 1u)},
                         .mipLevels = desc.mipLevels,
                         .arrayLayers = out.layers(),
                         .samples = VK_SAMPLE_COUNT_1_BIT,
                         .tiling = VK_IMAGE_TILING_OPTIMAL,
                         .usage = desc.usage,
                         .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                         .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    VK_CHECK(vkCreateImage(mDevice.device(), &ci, nullptr, &out.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(mDevice.device(), out.image, &req);
    out.alloc = mAllocator.allocate(req, MemoryUsage::GpuOnly, false);
    VK_CHECK(vkBindImageMemory(mDevice.device(), out.image, out.alloc.memory, out.alloc.offset));
    VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = out.image,
                             .viewType = desc.cube       ? VK_IMAGE_VIEW_TYPE_CUBE
                                         : desc.depth > 1 ? VK_IMAGE_VIEW_TYPE_3D
                                                          : VK_IMAGE_VIEW_TYPE_2D,
                             .format = desc.format,
                             .subresourceRange = {out.aspect, 0, desc.mipLevels, 0, out.layers()}};
    VK_CHECK(vkCreateImageView(mDevice.device(), &vi, nullptr, &out.view));
    mDevice.setName(out.image, VK_OBJECT_TYPE_IMAGE, name);
    mDevice.setName(out.view, VK_OBJECT_TYPE_IMAGE_VIEW, name + ".view");
    return out;
}

void GpuResources::destroyNow(GpuBuffer& b) {
    if (!b.buffer) return;
    if (b.texelView) vkDestroyBufferView(mDevice.device(), b.texelView, nullptr);
    vkDestroyBuffer(mDevice.device(), b.buffer, nullptr);
    mAllocator.free(b.alloc);
    b = GpuBuffer{};
}

void GpuResources::destroyNow(GpuImage& i) {
    if (!i.image) return;
    vkDestroyImageView(mDevice.device(), i.view, nullptr);
    vkDestroyImage(mDevice.device(), i.image, nullptr);
    mAllocator.free(i.alloc);
    i = GpuImage{};
}

VkImageView GpuResources::createView(const GpuImage& image, VkImageViewType type, uint32_t baseMip, uint32_t mips,
                                     const std::string& name) {
    VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = image.image,
                             .viewType = type,
                             .format = image.desc.format,
                             .subresourceRange = {image.aspect, baseMip, mips, 0, image.layers()}};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(mDevice.device(), &vi, nullptr, &view));
    mDevice.setName(view, VK_OBJECT_TYPE_IMAGE_VIEW, name);
    return view;
}

void GpuResources::destroyView(VkImageView view) {
    if (view) vkDestroyImageView(mDevice.device(), view, nullptr);
}

void GpuResources::immediateSubmit(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                   .commandPool = mPool,
                                   .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                   .commandBufferCount = 1};
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(mDevice.device(), &ai, &cmd));
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkCommandBufferSubmitInfo cbi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd};
    VkSubmitInfo2 si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cbi};
    VK_CHECK(vkQueueSubmit2(mDevice.queue(), 1, &si, mFence));
    VK_CHECK(vkWaitForFences(mDevice.device(), 1, &mFence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(mDevice.device(), 1, &mFence));
    vkFreeCommandBuffers(mDevice.device(), mPool, 1, &cmd);
}

void GpuResources::uploadBuffer(const GpuBuffer& dst, const void* data, VkDeviceSize size, VkDeviceSize dstOffset) {
    if (size == 0) return;
    GpuBuffer staging = createBuffer(size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, "penumbra.staging");
    std::memcpy(staging.mapped(), data, size);
    immediateSubmit([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, dstOffset, size};
        vkCmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &copy);
    });
    destroyNow(staging);
}

void GpuResources::uploadImage(const GpuImage& dst, const void* data, VkDeviceSize size) {
    GpuBuffer staging = createBuffer(size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, "penumbra.staging");
    std::memcpy(staging.mapped(), data, size);
    immediateSubmit([&](VkCommandBuffer cmd) {
        transitionImage(cmd, dst, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{.bufferOffset = 0,
                                 .imageSubresource = {dst.aspect, 0, 0, dst.layers()},
                                 .imageExtent = {dst.desc.extent.width, dst.desc.extent.height, 1}};
        vkCmdCopyBufferToImage(cmd, staging.buffer, dst.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        transitionImage(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    destroyNow(staging);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                     VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, uint32_t layers, uint32_t baseMip,
                     uint32_t mips) {
    VkImageMemoryBarrier2 b{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                            .srcStageMask = srcStage,
                            .srcAccessMask = srcAccess,
                            .dstStageMask = dstStage,
                            .dstAccessMask = dstAccess,
                            .oldLayout = from,
                            .newLayout = to,
                            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                            .image = image,
                            .subresourceRange = {aspect, baseMip, mips, 0, layers}};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &b};
    vkCmdPipelineBarrier2(cmd, &dep);
}

void transitionImage(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to,
                     VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                     VkAccessFlags2 dstAccess) {
    transitionImage(cmd, image.image, image.aspect, from, to, srcStage, srcAccess, dstStage, dstAccess, image.layers());
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    const VkMemoryBarrier2 b{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                             .srcStageMask = srcStage,
                             .srcAccessMask = srcAccess,
                             .dstStageMask = dstStage,
                             .dstAccessMask = dstAccess};
    const VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &b};
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace penumbra
