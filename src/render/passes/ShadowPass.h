// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/vulkan/GpuResources.h"

#include <span>

namespace penumbra {

struct DrawSubmission;
class FrameResources;
class PipelineCache;
class ResourceManager;
class VulkanDevice;

// Depth-only pass from the sun: an orthographic projection fitted to the scene's bounds,
// constant + slope-scaled depth bias. The map is sampled with a comparison sampler (PCF).
class ShadowPass {
public:
    static constexpr VkFormat kFormat = VK_FORMAT_D16_UNORM;

    ShadowPass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame,
               uint32_t resolution);
    ~ShadowPass();
    ShadowPass(const ShadowPass&) = delete;
    ShadowPass& operator=(const ShadowPass&) = delete;

    uint32_t resolution() const { return mMap.desc.extent.width; }
    // Recreates the map; no frame may be in flight.
    void resize(uint32_t resolution);
    struct LightFit {
        glm::mat4 viewProj{1.0f};
        float width = 1.0f;      // world extent of the map (the larger side)
        glm::vec2 extent{1.0f};  // world extent of the map along its u and v axes
        float depthRange = 1.0f; // world distance from the near to the far plane
    };
    // Orthographic light view-projection covering the box [boundsMin, boundsMax] seen from
    // direction `toSun` (robust to a light parallel to +Y and to empty or zero-size bounds).
    static LightFit fitLight(glm::vec3 toSun, glm::vec3 boundsMin, glm::vec3 boundsMax);
    // Draws the given casters (castShadows items of the camera-relative view); leaves the map in
    // DEPTH_STENCIL_READ_ONLY_OPTIMAL.
    void record(VkCommandBuffer cmd, std::span<const DrawItem* const> casters, const ResourceManager& resources,
                VkDescriptorSet frameSet, DrawSubmission& submission);

private:
    void createMap(uint32_t resolution);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    GpuImage mMap;
    VkSampler mSampler = VK_NULL_HANDLE;
    VkSampler mRawSampler = VK_NULL_HANDLE;
    // [0] back faces culled, [1] two-sided (the material's cull mode in the view).
    uint32_t mPipeline[2] = {};
    uint32_t mMaskPipelines[2][2] = {}; // masked casters: [..][1] with an albedo texture
};

} // namespace penumbra
