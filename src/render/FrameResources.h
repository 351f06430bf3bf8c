// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/GpuResources.h"
#include "render/vulkan/Pipelines.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace penumbra {

class VulkanDevice;

// Descriptor layouts, pipeline layouts and the per-frame uniform buffers and frame sets
// (set 0: FrameUniforms, shadow map, DFG LUT, water uniforms, lights).
class FrameResources {
public:
    FrameResources(VulkanDevice& device, GpuResources& resources);
    ~FrameResources();
    FrameResources(const FrameResources&) = delete;
    FrameResources& operator=(const FrameResources&) = delete;

    VkDescriptorSetLayout frameSetLayout() const { return mFrameLayout; }
    VkDescriptorSetLayout materialSetLayout() const { return mMaterialLayout; }
    VkPipelineLayout sceneLayout() const { return mSceneLayout; }
    VkDescriptorSetLayout computeSetLayout() const { return mComputeSetLayout; }
    VkPipelineLayout computeLayout() const { return mComputeLayout; } // frame set + compute set
    static const std::vector<BindingDesc>& computeBindings();

    VkDescriptorSet frameSet(uint32_t frame) const { return mFrames[frame].set; }
    void* uniforms(uint32_t frame) const { return mFrames[frame].uniforms.mapped(); }
    void* waterUniforms(uint32_t frame) const { return mFrames[frame].water.mapped(); }
    void* atmosphereUniforms(uint32_t frame) const { return mFrames[frame].atmosphere.mapped(); }
    // The slot's per-instance world matrices (binding 18, instance.glsl), persistently mapped.
    // reserveInstances makes room for `count` (at most the device's texel-buffer limit) and
    // returns the capacity; it may replace the buffer, so only for a slot whose fence was waited.
    uint32_t reserveInstances(uint32_t frame, uint64_t count);
    glm::mat4* instances(uint32_t frame) const;
    // What capture shaders (water_capture.vert) wrote; read only after the frame completed.
    std::vector<glm::vec4> capturedPositions(size_t count) const;
    // Points bindings 1 (comparison sampler) and 5 (raw depth, for the debug view) of every frame
    // set at the shadow map. Only while no frame is in flight.
    void setShadowMap(VkImageView view, VkSampler compareSampler, VkSampler rawSampler);
    // Points bindings 11..15 at the atmosphere's LUTs (in GENERAL layout). Only while no frame is
    // in flight.
    void setAtmosphereLuts(const std::array<VkImageView, 5>& views, VkSampler sampler);
    // Points bindings 16 and 17 at the IBL cubes (GENERAL layout). Only while no frame is in flight.
    void setIbl(VkImageView irradiance, VkImageView prefiltered, VkSampler sampler);

private:
    void createDfgLut();
    void allocateInstances(uint32_t frame, uint32_t capacity);

    struct PerFrame {
        GpuBuffer uniforms;
        GpuBuffer water;
        GpuBuffer atmosphere;
        GpuBuffer instances;
        uint32_t instanceCapacity = 0;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    VulkanDevice& mDevice;
    GpuResources& mResources;
    VkDescriptorSetLayout mFrameLayout = VK_NULL_HANDLE;
    VkDescriptorSetLayout mMaterialLayout = VK_NULL_HANDLE;
    VkPipelineLayout mSceneLayout = VK_NULL_HANDLE;
    VkDescriptorSetLayout mComputeSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mComputeLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    GpuBuffer mCapture;
    GpuImage mDfgLut;
    VkSampler mDfgSampler = VK_NULL_HANDLE;
    std::array<PerFrame, kFramesInFlight> mFrames;
};

} // namespace penumbra
