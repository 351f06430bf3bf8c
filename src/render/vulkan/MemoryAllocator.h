// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <cstdint>
#include <vector>

namespace penumbra {

class VulkanDevice;

enum class MemoryUsage : uint8_t {
    GpuOnly,  // device local
    Upload,   // host visible + coherent, persistently mapped (staging, per-frame uniforms)
    Readback, // host visible, cached where possible, persistently mapped
};

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // offset already applied
    uint32_t block = UINT32_MAX;
    explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

struct MemoryStats {
    VkDeviceSize reservedBytes = 0; // device memory held in blocks
    VkDeviceSize usedBytes = 0;     // sub-allocated
    uint32_t blockCount = 0;
    uint64_t liveAllocations = 0;
};

// Sub-allocates resources from large device-memory blocks: no vkAllocateMemory per resource.
// Linear (buffers) and optimal-tiling (images) resources live in separate blocks, so
// bufferImageGranularity never applies. Blocks are first-fit free lists; freed ranges merge,
// and a block that becomes empty is released.
class MemoryAllocator {
public:
    static constexpr VkDeviceSize kBlockSize = 32ull << 20;

    explicit MemoryAllocator(VulkanDevice& device);
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    Allocation allocate(const VkMemoryRequirements& req, MemoryUsage usage, bool linear);
    void free(const Allocation& allocation);
    MemoryStats stats() const;

private:
    struct Range {
        VkDeviceSize offset, size;
    };
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkDeviceSize size = 0;
        uint32_t memoryType = 0;
        bool linear = false;
        void* mapped = nullptr;
        std::vector<Range> freeRanges; // sorted by offset
        uint64_t allocations = 0;
    };

    uint32_t findMemoryType(uint32_t typeBits, MemoryUsage usage) const;
    bool tryAllocate(Block& block, const VkMemoryRequirements& req, Allocation& out, uint32_t blockIndex);

    VulkanDevice& mDevice;
    VkPhysicalDeviceMemoryProperties mProps{};
    std::vector<Block> mBlocks; // freed blocks keep their slot with memory == VK_NULL_HANDLE
    VkDeviceSize mUsed = 0;
    uint64_t mLive = 0;
};

} // namespace penumbra
