// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"
#include "render/ResourceManager.h"

namespace penumbra {

class FrameResources;
class PipelineCache;
class SceneTargets;
struct DrawSubmission;

// How the scene pass continues what earlier steps of the frame did.
struct ScenePassInput {
    bool colorWritten = false; // deferred lighting filled the HDR target (COLOR_ATTACHMENT_OPTIMAL)
    bool depthWritten = false; // a geometry pass laid down depth (DEPTH_STENCIL_READ_ONLY_OPTIMAL)
    bool skipDeferrable = false; // deferred: opaque scene.frag materials are already shaded
    SceneConstants opaque;       // opaque scene.frag materials
    SceneConstants other;        // every other material (blended ones, custom shaders)
};

// Shaded geometry (Blinn-Phong sun with shadows plus point and spot lights) into the RGBA16F HDR
// target: opaque draws, the sky where nothing was drawn, then blended surfaces back to front.
// Leaves the HDR image in SHADER_READ_ONLY_OPTIMAL.
class ScenePass {
public:
    ScenePass(PipelineCache& pipelines, FrameResources& frame);

    void record(VkCommandBuffer cmd, const SceneView& view, const RenderSettings& settings, const ScenePassInput& input,
                SceneTargets& targets, ResourceManager& resources, VkDescriptorSet frameSet, DrawSubmission& submission);

private:
    PipelineCache& mPipelines;
    FrameResources& mFrame;
    // [1]: the shadow-map debug view, [2]: a sun that adds no light, [3]: the physical sky (LUTs)
    uint32_t mSkyPipeline[4] = {};
};

} // namespace penumbra
