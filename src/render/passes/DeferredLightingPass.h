// SPDX-License-Identifier: MIT
#pragma once
#include "render/ResourceManager.h"

namespace penumbra {

class FrameResources;
class PipelineCache;
class SceneTargets;

// Tiled deferred lighting in compute (deferred.comp): reads the G-buffer and depth, writes every
// pixel of the HDR target (zero where nothing was drawn, for the sky). Expects the geometry
// pass's layouts; leaves the HDR target in COLOR_ATTACHMENT_OPTIMAL for the scene pass.
class DeferredLightingPass {
public:
    DeferredLightingPass(PipelineCache& pipelines, FrameResources& frame) : mPipelines(pipelines), mFrame(frame) {}

    // Builds the variant on first use; false (nothing recorded) if that fails.
    bool record(VkCommandBuffer cmd, const SceneConstants& constants, VkDescriptorSet frameSet, SceneTargets& targets);

private:
    PipelineCache& mPipelines;
    FrameResources& mFrame;
};

} // namespace penumbra
