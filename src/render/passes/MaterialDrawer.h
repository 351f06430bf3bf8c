// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"
#include "render/ResourceManager.h"

namespace penumbra {

class PipelineCache;

// Records draws of scene items with their materials' pipeline variants inside a render pass
// whose frame set is bound; rebinds pipelines only when they change.
class MaterialDrawer {
public:
    MaterialDrawer(VkCommandBuffer cmd, ResourceManager& resources, PipelineCache& pipelines, VkPipelineLayout layout,
                   uint64_t& drawCalls)
        : mCmd(cmd), mResources(resources), mPipelines(pipelines), mLayout(layout), mDrawCalls(drawCalls) {}

    // False when the item cannot be drawn (stale mesh or material, dead texture, no pipeline).
    bool draw(const DrawItem& item, const SceneConstants& constants);
    // Something else bound a pipeline.
    void invalidate() { mBound = VK_NULL_HANDLE; }

private:
    VkCommandBuffer mCmd;
    ResourceManager& mResources;
    PipelineCache& mPipelines;
    VkPipelineLayout mLayout;
    uint64_t& mDrawCalls;
    VkPipeline mBound = VK_NULL_HANDLE;
};

} // namespace penumbra
