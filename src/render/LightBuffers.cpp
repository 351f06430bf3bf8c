// SPDX-License-Identifier: MIT
#include "render/LightBuffers.h"

#include "render/FrameResources.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace penumbra {
namespace {

constexpr uint32_t kMinLightCapacity = 256;
constexpr VkDeviceSize kCounterWords = 4 + PENUMBRA_EVAL_COUNTERS;

// A hard-edged spot's step: (c - cosOuter) * 2^40 is exact in sign, and 1 once c exceeds cosOuter
// by 2^-40 (far below a float's resolution near 1).
constexpr float kHardSpotScale = 1099511627776.0f;

gpu::GpuLight toGpu(const LocalLight& l, const glm::mat4& view) {
    gpu::GpuLight g{};
    const bool lit = l.range > 0.0f;
    // A light of range <= 0 reaches nothing: d^2 * inf is never below 1 (lightReaches).
    g.positionInvRange2 = glm::vec4(l.position, lit ? 1.0f / (l.range * l.range) : std::numeric_limits<float>::infinity());
    float spotScale = 0.0f, spotOffset = 1.0f;
    if (l.spot) {
        const float cosOuter = std::clamp(l.cosOuter, -1.0f, 1.0f);
        spotScale = l.cosInner > cosOuter ? 1.0f / (l.cosInner - cosOuter) : kHardSpotScale;
        spotOffset = -cosOuter * spotScale;
    }
    g.color = glm::vec4(lit ? l.radiance : glm::vec3(0.0f), spotScale);
    g.direction = glm::vec4(l.direction, spotOffset);
    const glm::vec4 bounds = lightBoundingSphere(l);
    g.viewBounds = glm::vec4(glm::vec3(view * glm::vec4(glm::vec3(bounds), 1.0f)), lit ? bounds.w : 0.0f);
    return g;
}

} // namespace

glm::vec4 lightBoundingSphere(const LocalLight& l) {
    const float cosOuter = std::clamp(l.cosOuter, -1.0f, 1.0f);
    if (!l.spot || cosOuter <= 0.0f) return glm::vec4(l.position, l.range); // points, cones of 90 degrees or more
    if (cosOuter >= 0.70710678f) { // under 45 degrees: the sphere through the apex and the rim
        const float r = l.range / (2.0f * cosOuter);
        return glm::vec4(l.position + l.direction * r, r);
    }
    const float sinOuter = std::sqrt(std::max(0.0f, 1.0f - cosOuter * cosOuter)); // the rim is a great circle
    return glm::vec4(l.position + l.direction * (l.range * cosOuter), l.range * sinOuter);
}

LightBuffers::LightBuffers(VulkanDevice& device, GpuResources& resources, FrameResources& frame)
    : mDevice(device), mResources(resources), mFrame(frame) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        PerFrame& f = mFrames[i];
        f.counters = resources.createBuffer(kCounterWords * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                            MemoryUsage::Readback, "penumbra.lights.counters" + std::to_string(i));
        std::memset(f.counters.mapped(), 0, kCounterWords * 4);
        writeStorageBuffer(device, frame.frameSet(i), 8, f.counters.buffer, kCounterWords * 4);
        allocateLights(i, kMinLightCapacity);
    }
    resizeGrid(1, 1);
}

LightBuffers::~LightBuffers() {
    for (PerFrame& f : mFrames) {
        mResources.destroyNow(f.staging);
        mResources.destroyNow(f.lights);
        mResources.destroyNow(f.counters);
    }
    mResources.destroyNow(mGrid);
}

void LightBuffers::allocateLights(uint32_t index, uint32_t capacity) {
    PerFrame& f = mFrames[index];
    // Called only for a slot whose fence was waited on: nothing still reads the old buffers.
    mResources.destroyNow(f.staging);
    mResources.destroyNow(f.lights);
    const VkDeviceSize bytes = VkDeviceSize(capacity) * sizeof(gpu::GpuLight);
    const std::string n = "penumbra.lights" + std::to_string(index);
    f.staging = mResources.createBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, n + ".staging");
    f.lights = mResources.createBuffer(bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       MemoryUsage::GpuOnly, n);
    mResources.createTexelView(f.lights, VK_FORMAT_R32G32B32A32_SFLOAT, n + ".texels");
    f.capacity = capacity;
    writeUniformTexelBuffer(mDevice, mFrame.frameSet(index), 6, f.lights.texelView);
}

LightCounterValues LightBuffers::counters(uint32_t index) const {
    const auto* w = static_cast<const uint32_t*>(mFrames[index].counters.mapped());
    LightCounterValues v;
    v.overflowCells = w[0];
    v.maxCellCount = w[1];
    for (uint32_t i = 0; i < PENUMBRA_EVAL_COUNTERS; ++i) v.evaluated += w[4 + i];
    return v;
}

void LightBuffers::record(VkCommandBuffer cmd, uint32_t index, const std::vector<LocalLight>& lights,
                          const glm::mat4& view) {
    PerFrame& f = mFrames[index];
    if (lights.size() > f.capacity) {
        uint32_t capacity = f.capacity;
        while (capacity < lights.size()) capacity *= 2;
        allocateLights(index, capacity);
    }
    // Earlier frames' shader reads of the counters and lights come before this frame's writes.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdFillBuffer(cmd, f.counters.buffer, 0, kCounterWords * 4, 0);
    if (!lights.empty()) {
        auto* dst = static_cast<gpu::GpuLight*>(f.staging.mapped());
        for (size_t i = 0; i < lights.size(); ++i) dst[i] = toGpu(lights[i], view);
        const VkBufferCopy copy{0, 0, lights.size() * sizeof(gpu::GpuLight)};
        vkCmdCopyBuffer(cmd, f.staging.buffer, f.lights.buffer, 1, &copy);
    }
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void LightBuffers::recordHostRead(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

bool LightBuffers::gridTooSmall(uint32_t cells, uint32_t capacity) const {
    return uint64_t(cells) * (1ull + capacity) > mGridWords;
}

void LightBuffers::resizeGrid(uint32_t cells, uint32_t capacity) {
    mResources.destroyNow(mGrid);
    mGridWords = uint64_t(cells) * (1ull + capacity);
    mGrid = mResources.createBuffer(mGridWords * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                    MemoryUsage::GpuOnly, "penumbra.lights.grid");
    mResources.createTexelView(mGrid, VK_FORMAT_R32_UINT, "penumbra.lights.grid.texels");
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        writeStorageBuffer(mDevice, mFrame.frameSet(i), 7, mGrid.buffer, mGridWords * 4);
        writeUniformTexelBuffer(mDevice, mFrame.frameSet(i), 9, mGrid.texelView);
    }
}

void LightBuffers::recordGridReuse(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

} // namespace penumbra
