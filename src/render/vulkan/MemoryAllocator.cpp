// SPDX-License-Identifier: MIT
#include "render/vulkan/MemoryAllocator.h"

#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <string>

namespace penumbra {

MemoryAllocator::MemoryAllocator(VulkanDevice& device) : mDevice(device) {
    vkGetPhysicalDeviceMemoryProperties(device.physical(), &mProps);
}

MemoryAllocator::~MemoryAllocator() {
    for (Block& b : mBlocks)
        if (b.memory) vkFreeMemory(mDevice.device(), b.memory, nullptr);
}

uint32_t MemoryAllocator::findMemoryType(uint32_t typeBits, MemoryUsage usage) const {
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (usage) {
    case MemoryUsage::GpuOnly: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUsage::Upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUsage::Readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    uint32_t fallback = UINT32_MAX;
    for (uint32_t i = 0; i < mProps.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        const VkMemoryPropertyFlags f = mProps.memoryTypes[i].propertyFlags;
        if ((f & required) != required) continue;
        if ((f & preferred) == preferred) return i;
        if (fallback == UINT32_MAX) fallback = i;
    }
    return fallback;
}

bool MemoryAllocator::tryAllocate(Block& block, const VkMemoryRequirements& req, Allocation& out, uint32_t blockIndex) {
    for (size_t i = 0; i < block.freeRanges.size(); ++i) {
        Range& r = block.freeRanges[i];
        const VkDeviceSize aligned = (r.offset + req.alignment - 1) / req.alignment * req.alignment;
        if (aligned + req.size > r.offset + r.size) continue;
        const VkDeviceSize end = aligned + req.size;
        const Range before{r.offset, aligned - r.offset};
        const Range after{end, r.offset + r.size - end};
        block.freeRanges.erase(block.freeRanges.begin() + static_cast<ptrdiff_t>(i));
        if (after.size) block.freeRanges.insert(block.freeRanges.begin() + static_cast<ptrdiff_t>(i), after);
        if (before.size) block.freeRanges.insert(block.freeRanges.begin() + static_cast<ptrdiff_t>(i), before);
        out.memory = block.memory;
        out.offset = aligned;
        // The whole span including the alignment padding is returned on free.
        out.size = req.size;
        out.mapped = block.mapped ? static_cast<char*>(block.mapped) + aligned : nullptr;
        out.block = blockIndex;
        block.allocations++;
        return true;
    }
    return false;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& req, MemoryUsage usage, bool linear) {
    const uint32_t type = findMemoryType(req.memoryTypeBits, usage);
    if (type == UINT32_MAX) vkCheckFailed(VK_ERROR_FEATURE_NOT_PRESENT, "findMemoryType", __FILE__, __LINE__);
    Allocation out;
    for (uint32_t i = 0; i < mBlocks.size(); ++i) {
        Block& b = mBlocks[i];
        if (b.memory && b.memoryType == type && b.linear == linear && tryAllocate(b, req, out, i)) {
            mUsed += out.size;
            mLive++;
            return out;
        }
    }
    Block block;
    block.size = std::max(kBlockSize, (req.size + 65535) / 65536 * 65536);
    block.memoryType = type;
    block.linear = linear;
    VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                              .allocationSize = block.size,
                              .memoryTypeIndex = type};
    VK_CHECK(vkAllocateMemory(mDevice.device(), &info, nullptr, &block.memory));
    mDevice.setName(block.memory, VK_OBJECT_TYPE_DEVICE_MEMORY,
                    "penumbra.memblock." + std::to_string(mBlocks.size()) + (linear ? ".linear" : ".optimal"));
    if (mProps.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        VK_CHECK(vkMapMemory(mDevice.device(), block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped));
    block.freeRanges.push_back({0, block.size});
    uint32_t index = static_cast<uint32_t>(mBlocks.size());
    for (uint32_t i = 0; i < mBlocks.size(); ++i)
        if (!mBlocks[i].memory) { index = i; break; }
    if (index == mBlocks.size()) mBlocks.push_back(std::move(block));
    else mBlocks[index] = std::move(block);
    tryAllocate(mBlocks[index], req, out, index);
    mUsed += out.size;
    mLive++;
    return out;
}

void MemoryAllocator::free(const Allocation& a) {
    if (!a || a.block >= mBlocks.size()) return;
    Block& b = mBlocks[a.block];
    // Give back [offset, offset+size); padding before offset stays with the neighbour range,
    // which is merged below when adjacent.
    Range freed{a.offset, a.size};
    auto it = std::lower_bound(b.freeRanges.begin(), b.freeRanges.end(), freed.offset,
                               [](const Range& r, VkDeviceSize off) { return r.offset < off; });
    it = b.freeRanges.insert(it, freed);
    if (it + 1 != b.freeRanges.end() && it->offset + it->size == (it + 1)->offset) {
        it->size += (it + 1)->size;
        b.freeRanges.erase(it + 1);
    }
    if (it != b.freeRanges.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
        (it - 1)->size += it->size;
        b.freeRanges.erase(it);
    }
    mUsed -= a.size;
    mLive--;
    if (--b.allocations == 0) {
        vkFreeMemory(mDevice.device(), b.memory, nullptr);
        b = Block{};
    }
}

MemoryStats MemoryAllocator::stats() const {
    MemoryStats s;
    for (const Block& b : mBlocks) {
        if (!b.memory) continue;
        s.reservedBytes += b.size;
        s.blockCount++;
    }
    s.usedBytes = mUsed;
    s.liveAllocations = mLive;
    return s;
}

} // namespace penumbra
