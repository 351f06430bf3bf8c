// SPDX-License-Identifier: MIT
#include "render/SceneTargets.h"

#include "render/FrameResources.h"
#include "render/ResourceManager.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

namespace penumbra {

SceneTargets::SceneTargets(VulkanDevice& device, GpuResources& resources, FrameResources& frame, VkExtent2D extent)
    : mDevice(device), mResources(resources) {
    mNearest = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.sampler.targets");
    mPool = createDescriptorPool(device, FrameResources::computeBindings(), 1, "penumbra.pool.lightCompute");
    mComputeSet = allocateSet(device, mPool, frame.computeSetLayout(), "penumbra.set.lightCompute");
    create(extent);
}

SceneTargets::~SceneTargets() {
    destroy();
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    vkDestroySampler(mDevice.device(), mNearest, nullptr);
}

void SceneTargets::create(VkExtent2D extent) {
    mHdr = mResources.createImage({.extent = extent,
                                   .format = kHdrFormat,
                                   .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                            VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                            VK_IMAGE_USAGE_STORAGE_BIT},
                                  "penumbra.scene.hdr");
    mDepth = mResources.createImage({.extent = extent,
                                     .format = kDepthFormat,
                                     .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                                    "penumbra.scene.depth");
    writeImage(mDevice, mComputeSet, 0, mDepth.view, mNearest, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    writeStorageImage(mDevice, mComputeSet, 3, mHdr.view);
    // Until the G-buffer exists its bindings hold the depth view: no pass reads them then, but
    // every binding of a bound set must be valid (lavapipe dereferences them all).
    for (uint32_t b : {1u, 2u})
        writeImage(mDevice, mComputeSet, b, mDepth.view, mNearest, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
}

namespace {
constexpr VkFormat kFormats[kGBufferTargets] = {kGBufferFormat, kGBufferSurfaceFormat};
constexpr const char* kNames[kGBufferTargets] = {"penumbra.gbuffer.albedo", "penumbra.gbuffer.surface"};
constexpr uint32_t kBindings[kGBufferTargets] = {1, 2}; // set 1 of the light passes
} // namespace

void SceneTargets::createGBuffer() {
    for (int i = 0; i < kGBufferTargets; ++i) {
        mGBuffer[i] = mResources.createImage(
            {.extent = extent(), .format = kFormats[i], .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
            kNames[i]);
        writeImage(mDevice, mComputeSet, kBindings[i], mGBuffer[i].view, mNearest);
    }
}

void SceneTargets::ensureGBuffer() {
    if (!hasGBuffer()) createGBuffer();
}

void SceneTargets::destroy() {
    mResources.destroyNow(mHdr);
    mResources.destroyNow(mDepth);
    for (GpuImage& g : mGBuffer) mResources.destroyNow(g);
}

void SceneTargets::resize(VkExtent2D e) {
    if (e.width == extent().width && e.height == extent().height) return;
    const bool gbuffer = hasGBuffer();
    destroy();
    create(e);
    if (gbuffer) createGBuffer();
}

} // namespace penumbra
