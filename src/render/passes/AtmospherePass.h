// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "render/vulkan/GpuResources.h"

#include "interop.h"

#include <cstdint>

namespace penumbra {

class FrameResources;
class PipelineCache;
class VulkanDevice;

// Hillaire 2020's LUTs: transmittance and multiple scattering (recomputed when the atmosphere
// changes), the sky view (also when the sun or the camera's altitude moves) and the aerial
// perspective froxels (also when the view does). Kept in GENERAL layout: written as storage
// images, sampled through frame-set bindings 11..14.
class AtmospherePass {
public:
    AtmospherePass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame);
    ~AtmospherePass();
    AtmospherePass(const AtmospherePass&) = delete;
    AtmospherePass& operator=(const AtmospherePass&) = delete;

    // Records the dispatches of what `u` makes stale; false when nothing needed recomputing.
    // Sizes or precision changed in `s` recreate the images (only while no frame is in flight:
    // call before recording, after waiting, as the caller does for resizes).
    bool record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const AtmosphereSettings& s,
                const gpu::AtmosphereUniforms& u, const glm::mat4& invViewProj, const glm::vec3& sunDirection);
    // Whether record() would recreate the images for these settings.
    bool needsRecreate(const AtmosphereSettings& s) const;
    void recreate(const AtmosphereSettings& s);

private:
    void createImages(const AtmosphereSettings& s);
    void destroyImages();
    void dispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet, uint32_t x, uint32_t y);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    VkDescriptorSet mSet = VK_NULL_HANDLE;
    VkSampler mSampler = VK_NULL_HANDLE;
    GpuImage mTransmittance, mMultiScattering, mSkyView, mAerial, mIrradiance;
    AtmosphereSettings mSizes; // what the images were made for
    bool mHaveImages = false;
    // What the LUTs were computed for, to skip what did not change.
    uint64_t mBaseKey = 0, mSkyKey = 0, mAerialKey = 0;
};

} // namespace penumbra
