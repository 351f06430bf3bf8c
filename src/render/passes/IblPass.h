// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderContext.h"
#include "penumbra/render/RenderSettings.h"
#include "render/vulkan/GpuResources.h"

#include <cstdint>
#include <vector>

namespace penumbra {

class FrameResources;
class PipelineCache;
class VulkanDevice;

// Image-based lighting from the sky: the sky rendered into an environment cube (with its mip
// chain), its projection on 9 spherical harmonics and the irradiance map made from them, and a
// GGX-prefiltered map whose mips are roughness 0..1 (with the DFG LUT, Karis 2013's split sum);
// both maps octahedral 2D images (ibl_lookup.glsl).
// Rebuilt when the sky changes, one step a frame (the environment, the harmonics, then a
// prefiltered mip at a time) into the images in use: while the sky changes, the mips lag it by a
// few frames. The first build runs whole, so the first frame is lit. Images stay in GENERAL.
class IblPass {
public:
    IblPass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame);
    ~IblPass();
    IblPass(const IblPass&) = delete;
    IblPass& operator=(const IblPass&) = delete;

    // `skyKey` identifies the sky (0: none yet). Records this frame's step, if any; false when
    // nothing needed doing. Changed sizes recreate the images (the caller waits idle first:
    // needsRecreate).
    // physicalSky: the LUT sky, else the painted gradient (without the sun's glow and disc, whose
    // light is the sun's own).
    bool record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const IblSettings& s, uint64_t skyKey, bool physicalSky);
    bool needsRecreate(const IblSettings& s) const;
    // Copies the cubes to the host (immediate submission: only while no frame is in flight).
    IblImages readback();
    void recreate(const IblSettings& s);

    // Steps of a full rebuild: environment, harmonics and irradiance, then one per prefiltered mip.
    uint32_t steps() const { return 2 + mPrefilteredMips; }

private:
    void createImages(const IblSettings& s);
    void destroyImages();
    void recordStep(VkCommandBuffer cmd, VkDescriptorSet frameSet, uint32_t step, bool physicalSky);
    void bindAndDispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet, uint32_t set,
                         const glm::vec4& push, uint32_t x, uint32_t y, uint32_t z);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> mSets; // one per prefiltered mip (binding 3 differs)
    VkSampler mSampler = VK_NULL_HANDLE;
    GpuImage mEnvironment, mIrradiance, mPrefiltered;
    GpuBuffer mSh;
    VkImageView mEnvironmentStorage = VK_NULL_HANDLE, mIrradianceStorage = VK_NULL_HANDLE;
    std::vector<VkImageView> mPrefilteredStorage;
    IblSettings mSizes;
    uint32_t mEnvironmentMips = 1, mPrefilteredMips = 1;
    bool mHaveImages = false;
    uint64_t mBuiltKey = 0;    // the sky the images show (complete)
    uint64_t mBuildingKey = 0; // the sky being built, 0: none
    uint32_t mNextStep = 0;
};

} // namespace penumbra
