// SPDX-License-Identifier: MIT
#include "render/passes/AtmospherePass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include <cstring>
#include <vector>

namespace penumbra {
namespace {

const std::vector<BindingDesc> kStorageBindings{
    {0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    {4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
};

uint64_t hashBytes(uint64_t h, const void* data, size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

uint32_t groups(int size) { return uint32_t((size + 7) / 8); }

} // namespace

AtmospherePass::AtmospherePass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines,
                               FrameResources& frame)
    : mDevice(device), mResources(resources), mPipelines(pipelines), mFrame(frame) {
    mSetLayout = createSetLayout(device, kStorageBindings, "penumbra.layout.atmosphere");
    mLayout = createPipelineLayout(device, {frame.frameSetLayout(), mSetLayout}, {0, 0}, "penumbra.pipelineLayout.atmosphere");
    mPool = createDescriptorPool(device, kStorageBindings, 1, "penumbra.pool.atmosphere");
    mSet = allocateSet(device, mPool, mSetLayout, "penumbra.atmosphere.set");
    mSampler = createSampler(device, {.filter = VK_FILTER_LINEAR, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.sampler.atmosphere");
    createImages(AtmosphereSettings{});
}

AtmospherePass::~AtmospherePass() {
    destroyImages();
    VkDevice dev = mDevice.device();
    vkDestroySampler(dev, mSampler, nullptr);
    vkDestroyDescriptorPool(dev, mPool, nullptr);
    vkDestroyPipelineLayout(dev, mLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev, mSetLayout, nullptr);
}

bool AtmospherePass::needsRecreate(const AtmosphereSettings& s) const {
    const AtmosphereSettings& m = mSizes;
    return !mHaveImages || s.transmittanceWidth != m.transmittanceWidth ||
           s.transmittanceHeight != m.transmittanceHeight || s.multiScatteringSize != m.multiScatteringSize ||
           s.skyViewWidth != m.skyViewWidth || s.skyViewHeight != m.skyViewHeight || s.aerialSize != m.aerialSize ||
           s.aerialSlices != m.aerialSlices || s.fp16 != m.fp16;
}

void AtmospherePass::recreate(const AtmosphereSettings& s) {
    destroyImages();
    createImages(s);
}

void AtmospherePass::createImages(const AtmosphereSettings& s) {
    mSizes = s;
    const VkFormat format = s.fp16 ? VK_FORMAT_R16G16B16A16_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT;
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    auto make = [&](uint32_t w, uint32_t h, uint32_t d, const char* name) {
        return mResources.createImage({.extent = {w, h}, .format = format, .usage = usage, .depth = d}, name);
    };
    mTransmittance = make(uint32_t(s.transmittanceWidth), uint32_t(s.transmittanceHeight), 1, "atmosphere.transmittance");
    mMultiScattering = make(uint32_t(s.multiScatteringSize), uint32_t(s.multiScatteringSize), 1, "atmosphere.multiScattering");
    mSkyView = make(uint32_t(s.skyViewWidth), uint32_t(s.skyViewHeight), 1, "atmosphere.skyView");
    mAerial = make(uint32_t(s.aerialSize), uint32_t(s.aerialSize), uint32_t(s.aerialSlices), "atmosphere.aerial");
    mIrradiance = make(1, 1, 1, "atmosphere.skyIrradiance");
    mResources.immediateSubmit([&](VkCommandBuffer cmd) {
        for (GpuImage* image : {&mTransmittance, &mMultiScattering, &mSkyView, &mAerial, &mIrradiance}) {
            transitionImage(cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                            VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            const VkClearColorValue zero{};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(cmd, image->image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    });
    writeStorageImage(mDevice, mSet, 0, mTransmittance.view);
    writeStorageImage(mDevice, mSet, 1, mMultiScattering.view);
    writeStorageImage(mDevice, mSet, 2, mSkyView.view);
    writeStorageImage(mDevice, mSet, 3, mAerial.view);
    writeStorageImage(mDevice, mSet, 4, mIrradiance.view);
    mFrame.setAtmosphereLuts({mTransmittance.view, mMultiScattering.view, mSkyView.view, mAerial.view, mIrradiance.view},
                             mSampler);
    mHaveImages = true;
    mBaseKey = mSkyKey = mAerialKey = 0;
}

void AtmospherePass::destroyImages() {
    if (!mHaveImages) return;
    for (GpuImage* image : {&mTransmittance, &mMultiScattering, &mSkyView, &mAerial, &mIrradiance}) mResources.destroyNow(*image);
    mHaveImages = false;
}

void AtmospherePass::dispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet, uint32_t x, uint32_t y) {
    // Write after the previous frames' reads (they were recorded earlier in the queue).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(pipeline));
    const VkDescriptorSet sets[2] = {frameSet, mSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLayout, 0, 2, sets, 0, nullptr);
    vkCmdDispatch(cmd, x, y, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT);
}

bool AtmospherePass::record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const AtmosphereSettings& s,
                            const gpu::AtmosphereUniforms& u, const glm::mat4& invViewProj,
                            const glm::vec3& sunDirection) {
    // The medium alone; then the sun and the camera's altitude; then the view.
    uint64_t base = 1469598103934665603ull;
    base = hashBytes(base, &u.radii, sizeof(glm::vec4) * 6);
    base = hashBytes(base, &s.transmittanceSteps, sizeof(int));
    uint64_t sky = hashBytes(base, &u.camera, sizeof(u.camera));
    sky = hashBytes(sky, &sunDirection, sizeof(sunDirection));
    sky = hashBytes(sky, &s.skyViewSteps, sizeof(int));
    uint64_t aerial = hashBytes(sky, &invViewProj, sizeof(invViewProj));
    aerial = hashBytes(aerial, &u.aerial, sizeof(u.aerial));
    bool any = false;
    if (s.alwaysUpdate) mBaseKey = mSkyKey = mAerialKey = 0;
    if (base != mBaseKey) {
        const uint32_t transmittance = mPipelines.acquireBuiltIn(
            {.computeShader = "atmosphere_transmittance.comp", .layout = mLayout,
             .specialization = {uint32_t(s.transmittanceSteps)}, .name = "pipeline.atmosphere.transmittance"});
        const uint32_t multi = mPipelines.acquireBuiltIn({.computeShader = "atmosphere_multiscatter.comp",
                                                          .layout = mLayout,
                                                          .name = "pipeline.atmosphere.multiScattering"});
        dispatch(cmd, transmittance, frameSet, groups(s.transmittanceWidth), groups(s.transmittanceHeight));
        dispatch(cmd, multi, frameSet, groups(s.multiScatteringSize), groups(s.multiScatteringSize));
        mBaseKey = base;
        any = true;
    }
    if (sky != mSkyKey) {
        const uint32_t skyView = mPipelines.acquireBuiltIn(
            {.computeShader = "atmosphere_skyview.comp", .layout = mLayout,
             .specialization = {uint32_t(s.skyViewSteps)}, .name = "pipeline.atmosphere.skyView"});
        const uint32_t irradiance = mPipelines.acquireBuiltIn({.computeShader = "atmosphere_irradiance.comp",
                                                               .layout = mLayout,
                                                               .name = "pipeline.atmosphere.skyIrradiance"});
        dispatch(cmd, skyView, frameSet, groups(s.skyViewWidth), groups(s.skyViewHeight));
        dispatch(cmd, irradiance, frameSet, 1, 1);
        mSkyKey = sky;
        any = true;
    }
    if (aerial != mAerialKey) {
        const uint32_t ap = mPipelines.acquireBuiltIn(
            {.computeShader = "atmosphere_aerial.comp", .layout = mLayout, .name = "pipeline.atmosphere.aerial"});
        dispatch(cmd, ap, frameSet, groups(s.aerialSize), groups(s.aerialSize));
        mAerialKey = aerial;
        any = true;
    }
    return any;
}

} // namespace penumbra
