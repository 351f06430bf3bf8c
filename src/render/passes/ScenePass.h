// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/vulkan/GpuResources.h"

namespace penumbra {

class FrameResources;
class PipelineCache;
class ResourceManager;
class VulkanDevice;

// Opaque geometry with Blinn-Phong and the shadowed sun into an RGBA16F HDR target with depth,
// then the sky where nothing was drawn. Leaves the HDR image in SHADER_READ_ONLY_OPTIMAL.
class ScenePass {
public:
    static constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

    ScenePass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame,
              VkExtent2D extent);
    ~ScenePass();
    ScenePass(const ScenePass&) = delete;
    ScenePass& operator=(const ScenePass&) = delete;

    VkExtent2D extent() const { return mHdr.desc.extent; }
    // Recreates the targets; no frame may be in flight.
    void resize(VkExtent2D extent);
    void record(VkCommandBuffer cmd, const SceneView& view, const RenderSettings& settings, bool shadowsOn,
                ResourceManager& resources, VkDescriptorSet frameSet, uint64_t& drawCalls);
    const GpuImage& hdr() const { return mHdr; }

private:
    void createTargets(VkExtent2D extent);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    GpuImage mHdr;
    GpuImage mDepth;
    uint32_t mSkyPipeline = 0;
};

} // namespace penumbra
