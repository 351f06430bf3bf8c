// SPDX-License-Identifier: MIT
#pragma once
#include "render/ResourceManager.h"

namespace penumbra {

class FrameResources;
class PipelineCache;
class SceneTargets;

// Deferred lighting from the G-buffer, depth and the Forward+ tile lists, into every pixel of the
// HDR target (zero where nothing was drawn, for the sky): as a compute dispatch (deferred.comp)
// or a fullscreen fragment pass (deferred.frag), both running deferred_shading.glsl, so they give
// the same image. Expects the geometry pass's layouts; leaves the HDR target in
// COLOR_ATTACHMENT_OPTIMAL for the scene pass.
class DeferredLightingPass {
public:
    DeferredLightingPass(PipelineCache& pipelines, FrameResources& frame) : mPipelines(pipelines), mFrame(frame) {}

    // Builds the variant on first use; false (nothing recorded) if that fails.
    bool record(VkCommandBuffer cmd, const SceneConstants& constants, bool fragment, VkDescriptorSet frameSet,
                SceneTargets& targets);

private:
    void recordCompute(VkCommandBuffer cmd, VkPipeline pipeline, SceneTargets& targets);
    void recordFragment(VkCommandBuffer cmd, VkPipeline pipeline, SceneTargets& targets);

    PipelineCache& mPipelines;
    FrameResources& mFrame;
};

} // namespace penumbra
