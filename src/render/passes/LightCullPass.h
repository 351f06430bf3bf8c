// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <cstdint>

namespace penumbra {

class FrameResources;
class PipelineCache;
class SceneTargets;

// Fills the light grid in compute: per 16x16 tile from the depth pre-pass (Forward+,
// light_tiles.comp) or per cluster of the 16x9x24 grid (clustered, light_clusters.comp).
// The grid is ready for fragment shaders afterwards.
class LightCullPass {
public:
    LightCullPass(PipelineCache& pipelines, FrameResources& frame);

    void recordTiles(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneTargets& targets, uint32_t tilesX,
                     uint32_t tilesY);
    void recordClusters(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneTargets& targets);

private:
    void dispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet, const SceneTargets& targets,
                  uint32_t x, uint32_t y, uint32_t z);

    PipelineCache& mPipelines;
    FrameResources& mFrame;
    uint32_t mTiles = 0;
    uint32_t mClusters = 0;
};

} // namespace penumbra
