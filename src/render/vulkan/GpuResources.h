// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/MemoryAllocator.h"

#include <functional>
#include <string>
#include <vector>

namespace penumbra {

class VulkanDevice;

struct GpuBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    Allocation alloc;
    VkDeviceSize size = 0;
    VkBufferView texelView = VK_NULL_HANDLE; // whole-buffer texel view, when made (destroyed with the buffer)
    void* mapped() const { return alloc.mapped; }
};

struct ImageDesc {
    VkExtent2D extent{1, 1};
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    uint32_t mipLevels = 1;
    bool cube = false; // six layers, cube view
    uint32_t depth = 1; // > 1: a 3D image and view
};

struct GpuImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    Allocation alloc;
    ImageDesc desc;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t layers() const { return desc.cube ? 6u : 1u; }
};

// Vulkan objects waiting for the GPU to finish the frame that last used them (one list per frame
// in flight, flushed after that frame's fence wait).
struct Graveyard {
    std::vector<GpuBuffer> buffers;
    std::vector<GpuImage> images;
    std::vector<VkPipeline> pipelines;
    std::vector<VkSampler> samplers;
    std::vector<VkDescriptorPool> descriptorPools;
    void flush(VkDevice device, MemoryAllocator& allocator);
};

bool isDepthFormat(VkFormat format);

// Creates, uploads to and destroys buffers and images; every object gets a debug name.
class GpuResources {
public:
    GpuResources(VulkanDevice& device, MemoryAllocator& allocator);
    ~GpuResources();
    GpuResources(const GpuResources&) = delete;
    GpuResources& operator=(const GpuResources&) = delete;

    GpuBuffer createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory, const std::string& name);
    GpuImage createImage(const ImageDesc& desc, const std::string& name);
    // Gives `buffer` (made with a texel-buffer usage) a view of all of it as `format` texels.
    void createTexelView(GpuBuffer& buffer, VkFormat format, const std::string& name);
    void destroyNow(GpuBuffer& buffer);
    void destroyNow(GpuImage& image);
    // A further view of `image`: mip levels [baseMip, baseMip + mips), every layer (a 2D array of
    // a cube's six faces, for storage writes). Destroyed by the caller (destroyView).
    VkImageView createView(const GpuImage& image, VkImageViewType type, uint32_t baseMip, uint32_t mips,
                           const std::string& name);
    void destroyView(VkImageView view);

    // Records into a one-time command buffer, submits and waits (load-time work only).
    void immediateSubmit(const std::function<void(VkCommandBuffer)>& record);
    void uploadBuffer(const GpuBuffer& dst, const void* data, VkDeviceSize size, VkDeviceSize dstOffset = 0);
    // Uploads mip 0 of every layer (tightly packed layer after layer) and leaves the image in
    // SHADER_READ_ONLY_OPTIMAL.
    void uploadImage(const GpuImage& dst, const void* data, VkDeviceSize size);

    VulkanDevice& device() { return mDevice; }
    MemoryAllocator& allocator() { return mAllocator; }

private:
    VulkanDevice& mDevice;
    MemoryAllocator& mAllocator;
    VkCommandPool mPool = VK_NULL_HANDLE;
    VkFence mFence = VK_NULL_HANDLE;
};

// Synchronization2 image layout transition over all mips and layers.
void transitionImage(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to,
                     VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                     VkAccessFlags2 dstAccess);
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                     VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, uint32_t layers = 1,
                     uint32_t baseMip = 0, uint32_t mips = VK_REMAINING_MIP_LEVELS);

// Synchronization2 global memory barrier.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

} // namespace penumbra
