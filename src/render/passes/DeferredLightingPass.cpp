// SPDX-License-Identifier: MIT
#include "render/passes/DeferredLightingPass.h"

#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/SceneTargets.h"

#include "interop.h"

namespace penumbra {

bool DeferredLightingPass::record(VkCommandBuffer cmd, const SceneConstants& c, VkDescriptorSet frameSet,
                                  SceneTargets& targets) {
    auto pipeline = mPipelines.acquire({.computeShader = "deferred.comp",
                                        .layout = mFrame.computeLayout(),
                                        .specialization = {c.debugView, c.pcfRadius, c.shadows, 0u, c.lightMode, c.countLights},
                                        .name = "pipeline.deferredLighting"});
    if (!pipeline) return false;
    const GpuImage& hdr = targets.hdr();
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipelines.get(*pipeline));
    const VkDescriptorSet sets[2] = {frameSet, targets.computeSet()};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mFrame.computeLayout(), 0, 2, sets, 0, nullptr);
    const VkExtent2D e = targets.extent();
    vkCmdDispatch(cmd, (e.width + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE,
                  (e.height + PENUMBRA_TILE_SIZE - 1) / PENUMBRA_TILE_SIZE, 1);
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    return true;
}

} // namespace penumbra
