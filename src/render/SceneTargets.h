// SPDX-License-Identifier: MIT
#pragma once
#include "render/ResourceManager.h"
#include "render/vulkan/GpuResources.h"

namespace penumbra {

class FrameResources;
class VulkanDevice;

// The scene's render targets, shared by the scene-pass steps: the RGBA16F HDR colour (also a
// storage image for deferred lighting), D32 depth, and the deferred G-buffer (created on first
// use); plus the descriptor set (set 1) through which the light compute passes read and write them.
class SceneTargets {
public:
    static constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

    SceneTargets(VulkanDevice& device, GpuResources& resources, FrameResources& frame, VkExtent2D extent);
    ~SceneTargets();
    SceneTargets(const SceneTargets&) = delete;
    SceneTargets& operator=(const SceneTargets&) = delete;

    VkExtent2D extent() const { return mHdr.desc.extent; }
    // Recreates every target; no frame may be in flight.
    void resize(VkExtent2D extent);
    // Creates the G-buffer if it does not exist; no frame may be in flight.
    void ensureGBuffer();
    bool hasGBuffer() const { return mGBuffer[0].image != VK_NULL_HANDLE; }

    const GpuImage& hdr() const { return mHdr; }
    const GpuImage& depth() const { return mDepth; }
    const GpuImage& gbuffer(int i) const { return mGBuffer[i]; }
    VkDescriptorSet computeSet() const { return mComputeSet; }

private:
    void create(VkExtent2D extent);
    void createGBuffer();
    void destroy();

    VulkanDevice& mDevice;
    GpuResources& mResources;
    GpuImage mHdr;
    GpuImage mDepth;
    GpuImage mGBuffer[kGBufferTargets];
    VkSampler mNearest = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    VkDescriptorSet mComputeSet = VK_NULL_HANDLE;
};

} // namespace penumbra
