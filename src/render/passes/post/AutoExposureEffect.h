// SPDX-License-Identifier: MIT
#pragma once
#include "render/passes/post/PostEffect.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/GpuResources.h"

#include "interop.h"

#include <array>

namespace penumbra {

class PipelineCache;
class VulkanDevice;

// The state buffer's layout (exposure_state.glsl).
struct ExposureStateData {
    glm::vec4 values;  // x = adapted EV100, y = exposure multiplier, z = last target EV100, w = 1 once set
    glm::uvec4 counts; // x = pixels binned in the last frame
    uint32_t bins[PENUMBRA_EXPOSURE_BINS];
    uint32_t lastBins[PENUMBRA_EXPOSURE_BINS];
};

// Automatic exposure (exposure.auto or camera.exposureMode=auto): a compute pass bins the HDR
// image's log luminance (shared-memory bins, added to the state buffer's), a second one takes the
// percentile window's mean EV100 and adapts the exposure toward it (exposure_adapt.comp). The
// tone mapper reads the result from the same buffer, so the value never visits the CPU. The
// buffer is host visible: state() reads the last finished frame's values.
class AutoExposureEffect final : public PostEffect {
public:
    AutoExposureEffect(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines);
    ~AutoExposureEffect() override;
    AutoExposureEffect(const AutoExposureEffect&) = delete;
    AutoExposureEffect& operator=(const AutoExposureEffect&) = delete;

    void declare(PostFrame& frame) override;
    // No frame may be in flight for a consistent value.
    const ExposureStateData& state() const { return *static_cast<const ExposureStateData*>(mState.mapped()); }

private:
    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    GpuBuffer mState;
    VkDescriptorSetLayout mSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    std::array<VkDescriptorSet, kFramesInFlight> mSets{};
    VkSampler mSampler = VK_NULL_HANDLE;
    uint32_t mHistogram = 0, mAdapt = 0;
    bool mWasOn = false; // switching auto exposure on jumps to the first frame's target
};

} // namespace penumbra
