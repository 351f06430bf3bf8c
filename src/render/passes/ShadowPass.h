// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/vulkan/GpuResources.h"

#include <span>
#include <vector>

namespace penumbra {

struct DrawSubmission;
class FrameResources;
class PipelineCache;
class ResourceManager;
class VulkanDevice;

// Depth-only pass from the sun: an orthographic projection fitted to the scene's bounds, or 2..4
// cascades fitted to slices of the view (ShadowCascades.h) as tiles of one 2x2 depth atlas. The
// receivers are biased in the shaders (shadow_coord.glsl). The map is sampled with a comparison
// sampler (PCF).
class ShadowPass {
public:
    static constexpr VkFormat kFormat = VK_FORMAT_D16_UNORM;

    ShadowPass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame,
               uint32_t resolution);
    ~ShadowPass();
    ShadowPass(const ShadowPass&) = delete;
    ShadowPass& operator=(const ShadowPass&) = delete;

    // Texels along a side of one cascade (of the whole map with one cascade).
    uint32_t resolution() const { return mResolution; }
    int cascades() const { return mCascades; }
    // Recreates the map for `cascades` tiles of `resolution` texels; no frame may be in flight.
    void resize(uint32_t resolution, int cascades);
    struct LightFit {
        glm::mat4 viewProj{1.0f};
        float width = 1.0f;      // world extent of the map (the larger side)
        glm::vec2 extent{1.0f};  // world extent of the map along its u and v axes
        float depthRange = 1.0f; // world distance from the near to the far plane
        glm::mat4 view{1.0f};    // the light's view (world to light space, looking along -toSun)
        // The orthographic box in light space: x and y bounds, and the near/far distances along -z.
        glm::vec2 lo{-1.0f}, hi{1.0f};
        float nearPlane = 0.0f, farPlane = 1.0f;
    };
    // Orthographic light view-projection covering the box [boundsMin, boundsMax] seen from
    // direction `toSun` (robust to a light parallel to +Y and to empty or zero-size bounds).
    static LightFit fitLight(glm::vec3 toSun, glm::vec3 boundsMin, glm::vec3 boundsMax);
    // Draws casters[i] (castShadows items of the camera-relative view) into cascade i's tile with
    // FrameUniforms::cascadeViewProj[i], one span per cascade; leaves the map in
    // DEPTH_STENCIL_READ_ONLY_OPTIMAL.
    void record(VkCommandBuffer cmd, std::span<const std::vector<const DrawItem*>> casters,
                const ResourceManager& resources, VkDescriptorSet frameSet, DrawSubmission& submission);

private:
    void createMap(uint32_t resolution, int cascades);
    void recordCascade(VkCommandBuffer cmd, int cascade, std::span<const DrawItem* const> casters,
                       const ResourceManager& resources, DrawSubmission& submission, VkPipeline& bound);

    VulkanDevice& mDevice;
    GpuResources& mResources;
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    GpuImage mMap;
    uint32_t mResolution = 0;
    int mCascades = 1;
    VkSampler mSampler = VK_NULL_HANDLE;
    VkSampler mRawSampler = VK_NULL_HANDLE;
    // [0] back faces culled, [1] two-sided (the material's cull mode in the view).
    uint32_t mPipeline[2] = {};
    uint32_t mMaskPipelines[2][2] = {}; // masked casters: [..][1] with an albedo texture
};

} // namespace penumbra
