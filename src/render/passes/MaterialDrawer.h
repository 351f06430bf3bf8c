// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"
#include "render/DrawBatches.h"
#include "render/ResourceManager.h"

#include <vector>

namespace penumbra {

class PipelineCache;

// Records draws of scene items with their materials' pipeline variants inside a render pass
// whose frame set is bound; rebinds pipelines only when they change.
class MaterialDrawer {
public:
    MaterialDrawer(VkCommandBuffer cmd, ResourceManager& resources, PipelineCache& pipelines, VkPipelineLayout layout,
                   DrawSubmission& submission)
        : mCmd(cmd), mResources(resources), mPipelines(pipelines), mLayout(layout), mSubmission(submission) {}

    // The batch key of an item: items of scene.vert materials (which read their world matrix
    // per instance) merge by mesh and material when instancing is on; others draw one by one.
    BatchKey key(const DrawItem& item) const;
    // Batches `items` (see batchDraws) and draws each batch, the constants chosen per material
    // (`deferrable` for materials shaded by scene.frag's deferrable path, else `other`).
    void drawAll(std::span<const DrawItem* const> items, bool regroup, const SceneConstants& deferrable,
                 const SceneConstants& other);
    // False when the batch cannot be drawn (stale mesh or material, dead texture, no pipeline).
    bool draw(const DrawBatch& batch, const SceneConstants& constants);
    // Something else bound a pipeline.
    void invalidate() { mBound = VK_NULL_HANDLE; }

private:
    VkCommandBuffer mCmd;
    ResourceManager& mResources;
    PipelineCache& mPipelines;
    VkPipelineLayout mLayout;
    DrawSubmission& mSubmission;
    VkPipeline mBound = VK_NULL_HANDLE;
};

} // namespace penumbra
