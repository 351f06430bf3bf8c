// SPDX-License-Identifier: MIT
#include "render/passes/LightCullPass.h"

#include "render/FrameResources.h"
#include "render/LightBuffers.h"
#include "render/PipelineCache.h"
#include "render/SceneTargets.h"

#include "interop.h"

namespace penumbra {

LightCullPass::LightCullPass(PipelineCache& pipelines, FrameResources& frame) : mPipelines(pipelines), mFrame(frame) {
    mTiles = pipelines.acquireBuiltIn(
        {.computeShader = "light_tiles.comp", .layout = frame.computeLayout(), .name = "pipeline.lightTiles"});
    mClusters = pipelines.acquireBuiltIn(
        {.computeShader = "light_clusters.comp", .layout = frame.computeLayout(), .name = "pipeline.lightClusters"});
}

void LightCullPass::dispatch(VkCommandBuffer cmd, uint32_t pipeline, VkDescriptorSet frameSet,
                             const SceneTargets& targets, uint32_t x, uint32_t y, uint32_t z) {
    LightBuffers::recordGridReuse(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(pipeline));
    const VkDescriptorSet sets[2] = {frameSet, targets.computeSet()};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mFrame.computeLayout(), 0, 2, sets, 0, nullptr);
    vkCmdDispatch(cmd, x, y, z);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT);
}

void LightCullPass::recordTiles(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneTargets& targets,
                                uint32_t tilesX, uint32_t tilesY) {
    dispatch(cmd, mTiles, frameSet, targets, tilesX, tilesY, 1);
}

void LightCullPass::recordClusters(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneTargets& targets) {
    dispatch(cmd, mClusters, frameSet, targets, PENUMBRA_CLUSTERS_X, PENUMBRA_CLUSTERS_Y, 1); // a group per column of slices
}

} // namespace penumbra
