// SPDX-License-Identifier: MIT
#include "render/passes/IblPass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/ResourceManager.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <bit>
#include <string>

namespace penumbra {
namespace {

const std::vector<BindingDesc> kBindings{
    {0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},          // environment, mip 0
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},         // 9 SH coefficients
    {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},          // irradiance
    {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},          // one prefiltered mip
    {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT}, // environment, every mip
};
constexpr VkFormat kFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr uint32_t kShLevelSize = 16; // the environment mip the harmonics sum over

uint32_t mipCount(uint32_t size) { return uint32_t(std::bit_width(std::max(size, 1u))); }
uint32_t groups(uint32_t size) { return (size + 7) / 8; }

// Mip `mip` of an image (every layer) from one layout to another, around a blit or a copy.
void transitionMip(VkCommandBuffer cmd, VkImage image, uint32_t mip, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess) {
    transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, from, to, srcStage, srcAccess, dstStage, dstAccess,
                    VK_REMAINING_ARRAY_LAYERS, mip, 1);
}

} // namespace

IblPass::IblPass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame)
    : mDevice(device), mResources(resources), mPipelines(pipelines), mFrame(frame) {
    mSetLayout = createSetLayout(device, kBindings, "penumbra.layout.ibl");
    mLayout = createPipelineLayout(device, {frame.frameSetLayout(), mSetLayout},
                                   {sizeof(glm::vec4), VK_SHADER_STAGE_COMPUTE_BIT}, "penumbra.pipelineLayout.ibl");
    mSampler = createSampler(device, {.filter = VK_FILTER_LINEAR, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                      .mipmaps = true},
                             "penumbra.sampler.ibl");
    mSh = resources.createBuffer(9 * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::GpuOnly,
                                 "penumbra.ibl.sh");
    createImages(IblSettings{});
}

IblPass::~IblPass() {
    destroyImages();
    mResources.destroyNow(mSh);
    VkDevice dev = mDevice.device();
    vkDestroySampler(dev, mSampler, nullptr);
    vkDestroyPipelineLayout(dev, mLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev, mSetLayout, nullptr);
}

bool IblPass::needsRecreate(const IblSettings& s) const {
    return !mHaveImages || s.environmentSize != mSizes.environmentSize || s.specularSize != mSizes.specularSize ||
           s.irradianceSize != mSizes.irradianceSize;
}

void IblPass::recreate(const IblSettings& s) {
    destroyImages();
    createImages(s);
}

void IblPass::createImages(const IblSettings& s) {
    mSizes = s;
    const uint32_t envSize = uint32_t(std::clamp(s.environmentSize, 16, 1024));
    const uint32_t specSize = uint32_t(std::clamp(s.specularSize, 4, 1024));
    const uint32_t irrSize = uint32_t(std::clamp(s.irradianceSize, 1, 64));
    mEnvironmentMips = mipCount(envSize);
    mPrefilteredMips = std::min(mipCount(specSize), 6u); // roughness 0, 0.2, .. 1 at most
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    mEnvironment = mResources.createImage({.extent = {envSize, envSize}, .format = kFormat, .usage = usage,
                                           .mipLevels = mEnvironmentMips, .cube = true},
                                          "ibl.environment");
    // Octahedral 2D maps (ibl_lookup.glsl): one 2D fetch a pixel instead of a cube's.
    mIrradiance = mResources.createImage({.extent = {irrSize, irrSize}, .format = kFormat, .usage = usage}, "ibl.irradiance");
    mPrefiltered = mResources.createImage({.extent = {specSize, specSize}, .format = kFormat, .usage = usage,
                                           .mipLevels = mPrefilteredMips},
                                          "ibl.prefiltered");
    mEnvironmentStorage = mResources.createView(mEnvironment, VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, 1, "ibl.environment.storage");
    mIrradianceStorage = mResources.createView(mIrradiance, VK_IMAGE_VIEW_TYPE_2D, 0, 1, "ibl.irradiance.storage");
    for (uint32_t m = 0; m < mPrefilteredMips; ++m)
        mPrefilteredStorage.push_back(mResources.createView(mPrefiltered, VK_IMAGE_VIEW_TYPE_2D, m, 1,
                                                            "ibl.prefiltered.storage" + std::to_string(m)));
    mResources.immediateSubmit([&](VkCommandBuffer cmd) {
        for (GpuImage* image : {&mEnvironment, &mIrradiance, &mPrefiltered}) {
            transitionImage(cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                            VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            const VkClearColorValue zero{};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0,
                                                VK_REMAINING_ARRAY_LAYERS};
            vkCmdClearColorImage(cmd, image->image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    });
    mPool = createDescriptorPool(mDevice, kBindings, mPrefilteredMips, "penumbra.pool.ibl");
    for (uint32_t m = 0; m < mPrefilteredMips; ++m) {
        VkDescriptorSet set = allocateSet(mDevice, mPool, mSetLayout, "penumbra.ibl.set" + std::to_string(m));
        writeStorageImage(mDevice, set, 0, mEnvironmentStorage);
        writeStorageBuffer(mDevice, set, 1, mSh.buffer, 9 * sizeof(glm::vec4));
        writeStorageImage(mDevice, set, 2, mIrradianceStorage);
        writeStorageImage(mDevice, set, 3, mPrefilteredStorage[m]);
        writeImage(mDevice, set, 4, mEnvironment.view, mSampler, VK_IMAGE_LAYOUT_GENERAL);
        mSets.push_back(set);
    }
    mFrame.setIbl(mIrradiance.view, mPrefiltered.view, mSampler);
    mHaveImages = true;
    mBuiltKey = mBuildingKey = 0;
    mNextStep = 0;
}

void IblPass::destroyImages() {
    if (!mHaveImages) return;
    mResources.destroyView(mEnvironmentStorage);
    mResources.destroyView(mIrradianceStorage);
    for (VkImageView v : mPrefilteredStorage) mResources.destroyView(v);
    mPrefilteredStorage.clear();
    for (GpuImage* image : {&mEnvironment, &mIrradiance, &mPrefiltered}) mResources.destroyNow(*image);
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    mSets.clear();
    mHaveImages = false;
}

void IblPass::bindAndDispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet, uint32_t set,
                              const glm::vec4& push, uint32_t x, uint32_t y, uint32_t z) {
    // Write after the previous frames' reads (earlier in the queue), read by what follows.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(pipeline));
    const VkDescriptorSet sets[2] = {frameSet, mSets[set]};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLayout, 0, 2, sets, 0, nullptr);
    vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, x, y, z);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                      VK_PIPELINE_STAGE_2_BLIT_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

void IblPass::recordStep(VkCommandBuffer cmd, VkDescriptorSet frameSet, uint32_t step, bool physicalSky) {
    const uint32_t envSize = mEnvironment.desc.extent.width;
    if (step == 0) {
        // The sky without the sun's glow and disc (kSunLit off), physical or painted.
        const uint32_t env = mPipelines.acquireBuiltIn(
            {.computeShader = "ibl_environment.comp",
             .layout = mLayout,
             .specialization = sceneSpecialization({.sunLit = 0, .physicalSky = physicalSky ? 1u : 0u}, 0),
             .name = physicalSky ? "pipeline.ibl.environment.physical" : "pipeline.ibl.environment.gradient"});
        bindAndDispatch(cmd, env, frameSet, 0, glm::vec4(0.0f), groups(envSize), groups(envSize), 6);
        // The mip chain for filtered lookups: each level a linear blit of the one above.
        for (uint32_t m = 1; m < mEnvironmentMips; ++m) {
            const int32_t src = int32_t(std::max(envSize >> (m - 1), 1u)), dst = int32_t(std::max(envSize >> m, 1u));
            const VkImageBlit blit{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m - 1, 0, 6},
                                   .srcOffsets = {{0, 0, 0}, {src, src, 1}},
                                   .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m, 0, 6},
                                   .dstOffsets = {{0, 0, 0}, {dst, dst, 1}}};
            const VkImage image = mEnvironment.image;
            constexpr VkPipelineStageFlags2 kShaders =
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
            transitionMip(cmd, image, m - 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            transitionMip(cmd, image, m, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kShaders,
                          VK_ACCESS_2_SHADER_READ_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &blit, VK_FILTER_LINEAR);
            transitionMip(cmd, image, m - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                          VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, kShaders,
                          VK_ACCESS_2_SHADER_READ_BIT);
            transitionMip(cmd, image, m, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                          VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          kShaders | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
        }
    } else if (step == 1) {
        const uint32_t sh = mPipelines.acquireBuiltIn(
            {.computeShader = "ibl_sh.comp", .layout = mLayout, .name = "pipeline.ibl.sh"});
        const uint32_t irradiance = mPipelines.acquireBuiltIn(
            {.computeShader = "ibl_irradiance.comp", .layout = mLayout, .name = "pipeline.ibl.irradiance"});
        const uint32_t level = mipCount(envSize) > mipCount(kShLevelSize) ? mipCount(envSize) - mipCount(kShLevelSize) : 0;
        const float size = float(std::max(envSize >> level, 1u));
        bindAndDispatch(cmd, sh, frameSet, 0, {float(level), size, 0.0f, 0.0f}, 1, 1, 1);
        const uint32_t irrSize = mIrradiance.desc.extent.width;
        bindAndDispatch(cmd, irradiance, frameSet, 0, glm::vec4(0.0f), groups(irrSize), groups(irrSize), 1);
    } else {
        const uint32_t m = step - 2;
        const uint32_t prefilter = mPipelines.acquireBuiltIn(
            {.computeShader = "ibl_prefilter.comp", .layout = mLayout, .name = "pipeline.ibl.prefilter"});
        const uint32_t size = std::max(mPrefiltered.desc.extent.width >> m, 1u);
        const float roughness = mPrefilteredMips > 1 ? float(m) / float(mPrefilteredMips - 1) : 0.0f;
        // Roughness 0 is the mirror: one sample along n (at lod 0) is its whole lobe.
        const int samples = m == 0 ? 1 : std::clamp(mSizes.samples, 1, 4096);
        bindAndDispatch(cmd, prefilter, frameSet, m, {roughness, float(samples), float(envSize), 0.0f}, groups(size),
                        groups(size), 1);
    }
}

IblImages IblPass::readback() {
    struct Part {
        const GpuImage* image;
        uint32_t mip;
        std::vector<glm::vec3>* out;
    };
    IblImages out;
    out.environment.size = mEnvironment.desc.extent.width;
    out.irradiance.size = mIrradiance.desc.extent.width;
    out.prefiltered.resize(mPrefilteredMips);
    std::vector<std::vector<glm::vec3>> environment(1);
    std::vector<Part> parts{{&mEnvironment, 0, &environment[0]}, {&mIrradiance, 0, &out.irradiance.texels}};
    for (uint32_t m = 0; m < mPrefilteredMips; ++m) {
        out.prefiltered[m].size = std::max(mPrefiltered.desc.extent.width >> m, 1u);
        parts.push_back({&mPrefiltered, m, &out.prefiltered[m].texels});
    }
    VkDeviceSize bytes = 0;
    std::vector<VkDeviceSize> offsets;
    for (const Part& p : parts) {
        const uint32_t size = std::max(p.image->desc.extent.width >> p.mip, 1u);
        offsets.push_back(bytes);
        bytes += VkDeviceSize(size) * size * p.image->layers() * 8; // RGBA16F
    }
    GpuBuffer staging = mResources.createBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                                                "penumbra.ibl.readback");
    mResources.immediateSubmit([&](VkCommandBuffer cmd) {
        for (size_t i = 0; i < parts.size(); ++i) {
            const Part& p = parts[i];
            const uint32_t size = std::max(p.image->desc.extent.width >> p.mip, 1u);
            transitionMip(cmd, p.image->image, p.mip, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
            const VkBufferImageCopy region{.bufferOffset = offsets[i],
                                           .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, p.mip, 0, p.image->layers()},
                                           .imageExtent = {size, size, 1}};
            vkCmdCopyImageToBuffer(cmd, p.image->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
            transitionMip(cmd, p.image->image, p.mip, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                          VK_ACCESS_2_MEMORY_READ_BIT);
        }
    });
    const auto* halves = static_cast<const uint16_t*>(staging.mapped());
    for (size_t i = 0; i < parts.size(); ++i) {
        const Part& p = parts[i];
        const uint32_t size = std::max(p.image->desc.extent.width >> p.mip, 1u);
        const uint16_t* h = halves + offsets[i] / 2;
        p.out->resize(size_t(size) * size * p.image->layers());
        for (glm::vec3& t : *p.out) {
            t = {glm::unpackHalf1x16(h[0]), glm::unpackHalf1x16(h[1]), glm::unpackHalf1x16(h[2])};
            h += 4;
        }
    }
    const size_t face = size_t(out.environment.size) * out.environment.size;
    for (uint32_t f = 0; f < 6; ++f)
        out.environment.faces[f].assign(environment[0].begin() + std::ptrdiff_t(f * face),
                                        environment[0].begin() + std::ptrdiff_t((f + 1) * face));
    mResources.destroyNow(staging);
    return out;
}

bool IblPass::record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const IblSettings& s, uint64_t skyKey,
                     bool physicalSky) {
    mSizes.samples = s.samples; // the sample count needs no new images
    if (mBuildingKey == 0) {
        if (skyKey == mBuiltKey && !s.alwaysUpdate) return false;
        mBuildingKey = skyKey;
        mNextStep = 0;
    }
    // Nothing shown yet (the first build, or after a resize): every step now.
    const bool whole = mBuiltKey == 0 || s.rebuildAtOnce;
    do {
        recordStep(cmd, frameSet, mNextStep++, physicalSky);
    } while (whole && mNextStep < steps());
    if (mNextStep >= steps()) {
        mBuiltKey = mBuildingKey;
        mBuildingKey = 0;
    }
    return true;
}

} // namespace penumbra
