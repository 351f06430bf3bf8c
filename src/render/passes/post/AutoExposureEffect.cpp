// SPDX-License-Identifier: MIT
#include "render/passes/post/AutoExposureEffect.h"

#include "penumbra/render/PhysicalCamera.h"
#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <cstring>

namespace penumbra {
namespace {

const std::vector<BindingDesc> kBindings{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
};
constexpr uint32_t kPushSize = sizeof(gpu::ExposureAdaptPush);
static_assert(sizeof(gpu::ExposureHistogramPush) <= kPushSize);
static_assert(sizeof(ExposureStateData) == 32 + 8 * PENUMBRA_EXPOSURE_BINS);

} // namespace

AutoExposureEffect::AutoExposureEffect(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines)
    : mDevice(device), mResources(resources), mPipelines(pipelines) {
    mState = resources.createBuffer(sizeof(ExposureStateData), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload,
                                    "penumbra.exposure.state");
    std::memset(mState.mapped(), 0, sizeof(ExposureStateData));
    mSetLayout = createSetLayout(device, kBindings, "penumbra.layout.exposure");
    mLayout = createPipelineLayout(device, {mSetLayout}, {kPushSize, VK_SHADER_STAGE_COMPUTE_BIT},
                                   "penumbra.pipelineLayout.exposure");
    mPool = createDescriptorPool(device, kBindings, kFramesInFlight, "penumbra.exposure.pool");
    for (VkDescriptorSet& set : mSets) {
        set = allocateSet(device, mPool, mSetLayout, "penumbra.exposure.set");
        writeStorageBuffer(device, set, 1, mState.buffer, VK_WHOLE_SIZE);
    }
    mSampler = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.sampler.exposure");
    mHistogram = pipelines.acquireBuiltIn(
        {.computeShader = "exposure_histogram.comp", .layout = mLayout, .name = "pipeline.exposure.histogram"});
    mAdapt = pipelines.acquireBuiltIn(
        {.computeShader = "exposure_adapt.comp", .layout = mLayout, .name = "pipeline.exposure.adapt"});
}

AutoExposureEffect::~AutoExposureEffect() {
    vkDestroySampler(mDevice.device(), mSampler, nullptr);
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    vkDestroyPipelineLayout(mDevice.device(), mLayout, nullptr);
    vkDestroyDescriptorSetLayout(mDevice.device(), mSetLayout, nullptr);
    mResources.destroyNow(mState);
}

void AutoExposureEffect::declare(PostFrame& f) {
    // Every frame writes and reads the state in order on the one queue: it starts after the last
    // frame's writes (compute) and reads (the tone mapper), and ends visible to the host.
    f.exposureBuffer = mState.buffer;
    f.exposureState = f.graph.importBuffer(
        "exposure.state", mState.buffer,
        {.writeStages = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
         .writeAccess = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
         .readStages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT},
        {.visibleStages = VK_PIPELINE_STAGE_2_HOST_BIT, .visibleAccess = VK_ACCESS_2_HOST_READ_BIT}, false);
    const bool on = exposureMode(f.settings) == ExposureMode::Auto;
    f.autoExposure = on;
    const bool reset = on && !mWasOn;
    mWasOn = on;
    if (!on) return;
    const AutoExposureSettings& s = f.settings.exposure;
    const float minEv = s.histogramMinEv, maxEv = std::max(s.histogramMaxEv, s.histogramMinEv + 1.0f);
    const float binsPerEv = float(PENUMBRA_EXPOSURE_BINS) / (maxEv - minEv);
    const VkDescriptorSet set = mSets[f.frameIndex];
    const FrameGraph::Id hdr = f.hdr;
    const int stride = std::clamp(s.histogramStride, 1, 64);
    gpu::ExposureHistogramPush histogram{};
    histogram.params = {kNitsPerUnit, minEv, binsPerEv, 0.0f};
    f.graph.addPass("exposure.histogram",
                    {{hdr, GraphAccess::SampledCompute}, {f.exposureState, GraphAccess::StorageReadWriteCompute}},
                    [this, set, hdr, histogram, stride](VkCommandBuffer cmd, const FrameGraph& g) mutable {
                        const GraphImage& image = g.image(hdr);
                        writeImage(mDevice, set, 0, image.view, mSampler);
                        histogram.size = {int(image.extent.width), int(image.extent.height), stride, 0};
                        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(mHistogram));
                        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLayout, 0, 1, &set, 0, nullptr);
                        vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(histogram), &histogram);
                        // 16x16 invocations of 4x4 samples each (exposure_histogram.comp).
                        const uint32_t span = 64u * uint32_t(stride);
                        vkCmdDispatch(cmd, (image.extent.width + span - 1) / span, (image.extent.height + span - 1) / span, 1);
                    });
    const float lo = std::clamp(s.lowPercent, 0.0f, 100.0f) / 100.0f;
    gpu::ExposureAdaptPush adapt{};
    adapt.window = {lo, std::clamp(s.highPercent / 100.0f, lo, 1.0f), std::min(s.minEv, s.maxEv), std::max(s.minEv, s.maxEv)};
    adapt.speed = {std::max(s.speedUp, 0.0f), std::max(s.speedDown, 0.0f), std::max(f.dt, 0.0f), f.settings.post.exposureEv};
    adapt.units = {kNitsPerUnit, minEv, binsPerEv, reset ? 1.0f : 0.0f};
    adapt.fallback = {std::clamp(cameraEv100(f.settings), adapt.window.z, adapt.window.w), 0.0f, 0.0f, 0.0f};
    f.graph.addPass("exposure.adapt", {{f.exposureState, GraphAccess::StorageReadWriteCompute}},
                    [this, set, adapt](VkCommandBuffer cmd, const FrameGraph&) {
                        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(mAdapt));
                        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLayout, 0, 1, &set, 0, nullptr);
                        vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(adapt), &adapt);
                        vkCmdDispatch(cmd, 1, 1, 1);
                    });
}

} // namespace penumbra
