// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"
#include "render/ResourceManager.h"

namespace penumbra {

class FrameResources;
class PipelineCache;
class SceneTargets;
struct DrawSubmission;

// Opaque geometry without lighting, before the light passes: the Forward+ depth pre-pass
// (MaterialPass::DepthOnly) or the deferred G-buffer (MaterialPass::GBuffer). Only materials
// shaded by scene.frag take part; the others are drawn by the scene pass. Leaves depth in
// DEPTH_STENCIL_READ_ONLY_OPTIMAL and the G-buffer in SHADER_READ_ONLY_OPTIMAL for compute.
class GeometryPass {
public:
    GeometryPass(PipelineCache& pipelines, FrameResources& frame) : mPipelines(pipelines), mFrame(frame) {}

    void record(VkCommandBuffer cmd, MaterialPass pass, const SceneConstants& constants, const SceneView& view,
                SceneTargets& targets, ResourceManager& resources, VkDescriptorSet frameSet, DrawSubmission& submission);

private:
    PipelineCache& mPipelines;
    FrameResources& mFrame;
};

} // namespace penumbra
