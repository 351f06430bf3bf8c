// SPDX-License-Identifier: MIT
#include "render/passes/ShadowPass.h"

#include "render/DrawBatches.h"
#include "render/FrameResources.h"
#include "render/PipelineCache.h"
#include "render/ResourceManager.h"
#include "render/ShadowCascades.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace penumbra {

ShadowPass::ShadowPass(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines, FrameResources& frame,
                       uint32_t resolution)
    : mDevice(device), mResources(resources), mPipelines(pipelines), mFrame(frame) {
    // Lavapipe and others may not filter D32 linearly; then PCF runs on nearest comparisons.
    const bool linear = device.formatSupports(kFormat, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
    mSampler = createSampler(device,
                             {.filter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST,
                              .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER,
                              .compare = true},
                             "penumbra.sampler.shadow");
    mRawSampler = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                                "penumbra.sampler.shadowRaw");
    // A caster culls the faces its material culls in the view: what the camera cannot see of a
    // single-sided surface casts no shadow either, and lavapipe sets up half the triangles. The
    // light's projection does not flip Y as the camera's does, so the faces turned away from the
    // sun wind clockwise here: culling "front" faces culls those.
    for (uint32_t twoSided = 0; twoSided < 2; ++twoSided) {
        const VkCullModeFlags cull = twoSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_FRONT_BIT;
        const std::string suffix = twoSided ? ".twoSided" : "";
        PipelineKey key{.vertexShader = "shadow.vert",
                        .vertexInput = VertexInput::PositionOnly,
                        .cullMode = cull,
                        .depthFormat = kFormat,
                        .layout = frame.sceneLayout(),
                        .name = "pipeline.shadow" + suffix};
        mPipeline[twoSided] = pipelines.acquireBuiltIn(key);
        key.vertexShader = "shadow_mask.vert";
        key.fragmentShader = "shadow_mask.frag";
        key.vertexInput = VertexInput::Full;
        for (uint32_t textured = 0; textured < 2; ++textured) {
            key.specialization = {textured};
            key.name = (textured ? "pipeline.shadow.maskTextured" : "pipeline.shadow.mask") + suffix;
            mMaskPipelines[twoSided][textured] = pipelines.acquireBuiltIn(key);
        }
    }
    createMap(resolution, 1);
}

ShadowPass::~ShadowPass() {
    mResources.destroyNow(mMap);
    vkDestroySampler(mDevice.device(), mSampler, nullptr);
    vkDestroySampler(mDevice.device(), mRawSampler, nullptr);
}

void ShadowPass::createMap(uint32_t resolution, int cascades) {
    mResolution = resolution;
    mCascades = std::clamp(cascades, 1, kMaxCascades);
    const uint32_t size = cascadeAtlasSize(resolution, mCascades);
    mMap = mResources.createImage({.extent = {size, size},
                                   .format = kFormat,
                                   .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                                  "penumbra.shadow.map");
    // The map is always bound; give it a valid layout before the first shadow pass runs.
    mResources.immediateSubmit([&](VkCommandBuffer cmd) {
        transitionImage(cmd, mMap, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    mFrame.setShadowMap(mMap.view, mSampler, mRawSampler);
}

void ShadowPass::resize(uint32_t resolution, int cascades) {
    if (resolution == mResolution && std::clamp(cascades, 1, kMaxCascades) == mCascades) return;
    mResources.destroyNow(mMap);
    createMap(resolution, cascades);
}

ShadowPass::LightFit ShadowPass::fitLight(glm::vec3 toSun, glm::vec3 bmin, glm::vec3 bmax) {
    const glm::vec3 centre = 0.5f * (bmin + bmax);
    const float radius = std::max(0.5f * glm::length(bmax - bmin), 0.5f);
    const glm::vec3 dir = glm::normalize(toSun);
    // lookAt degenerates when the light is parallel to the up vector.
    const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(centre + dir * (2.0f * radius), centre, up);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? bmax.x : bmin.x, (i & 2) ? bmax.y : bmin.y, (i & 4) ? bmax.z : bmin.z};
        const glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float margin = 0.01f * radius;
    LightFit fit;
    fit.viewProj =
        glm::ortho(lo.x - margin, hi.x + margin, lo.y - margin, hi.y + margin, -hi.z - margin, -lo.z + margin) * view;
    fit.extent = glm::vec2(hi.x - lo.x, hi.y - lo.y) + 2.0f * margin;
    fit.width = std::max(fit.extent.x, fit.extent.y);
    fit.depthRange = hi.z - lo.z + 2.0f * margin;
    fit.view = view;
    fit.lo = glm::vec2(lo) - margin;
    fit.hi = glm::vec2(hi) + margin;
    fit.nearPlane = -hi.z - margin;
    fit.farPlane = -lo.z + margin;
    return fit;
}

void ShadowPass::record(VkCommandBuffer cmd, std::span<const std::vector<const DrawItem*>> casters,
                        const ResourceManager& resources, VkDescriptorSet frameSet, DrawSubmission& submission) {
    transitionImage(cmd, mMap, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    // Only the tiles in use are cleared (two cascades: the top half of the atlas).
    const int count = std::min(mCascades, int(casters.size()));
    const uint32_t rows = count > 2 ? 2u : 1u;
    const VkExtent2D extent{mMap.desc.extent.width, count > 1 ? rows * mResolution : mMap.desc.extent.height};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = mMap.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, extent},
                       .layerCount = 1,
                       .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &ri);
    const VkPipelineLayout layout = mFrame.sceneLayout();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frameSet, 0, nullptr);
    VkPipeline bound = VK_NULL_HANDLE;
    for (int cascade = 0; cascade < count; ++cascade) {
        if (count == 1) {
            setFullViewport(cmd, extent);
        } else {
            const glm::vec3 tile = cascadeTile(cascade, count);
            const float side = tile.z * float(mMap.desc.extent.width);
            const VkViewport vp{tile.x * float(mMap.desc.extent.width), tile.y * float(mMap.desc.extent.width), side, side,
                                0, 1};
            const VkRect2D scissor{{int32_t(vp.x), int32_t(vp.y)}, {mResolution, mResolution}};
            vkCmdSetViewport(cmd, 0, 1, &vp);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
        }
        recordCascade(cmd, cascade, casters[size_t(cascade)], resources, submission, bound);
    }
    vkCmdEndRendering(cmd);
    transitionImage(cmd, mMap, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

void ShadowPass::recordCascade(VkCommandBuffer cmd, int cascade, std::span<const DrawItem* const> casters,
                               const ResourceManager& resources, DrawSubmission& submission, VkPipeline& bound) {
    const VkPipelineLayout layout = mFrame.sceneLayout();
    // Depth only: the map holds the nearest depth whatever the order, so casters of one mesh and
    // pipeline (and, masked, material) merge wherever they are.
    std::vector<const DrawItem*> items;
    std::vector<BatchKey> keys;
    items.reserve(casters.size());
    keys.reserve(casters.size());
    for (const DrawItem* d : casters) {
        if (!resources.mesh(d->mesh)) continue;
        // Masked materials cast the shadow of what they leave of the surface.
        const GpuMaterial* material = resources.material(d->material);
        const bool masked = material && material->desc.blend == BlendMode::Mask;
        if (masked && !resources.texturesAlive(material->desc)) continue;
        // Materials that cull nothing (or front faces) cast from both sides.
        const uint32_t twoSided = !material || material->desc.cull != CullMode::Back ? 1 : 0;
        const uint32_t pipeline = masked ? mMaskPipelines[twoSided][material->desc.albedoTexture ? 1 : 0] : mPipeline[twoSided];
        items.push_back(d);
        keys.push_back({.mesh = d->mesh.bits,
                        .material = masked ? d->material.bits : 0u,
                        .variant = pipeline,
                        .mergeable = submission.instancing});
    }
    for (const DrawBatch& b : batchDraws(items, keys, true, submission.instances)) {
        const DrawItem& d = *b.item;
        const GpuMesh* mesh = resources.mesh(d.mesh);
        const GpuMaterial* material = resources.material(d.material);
        const bool masked = material && material->desc.blend == BlendMode::Mask;
        const uint32_t twoSided = !material || material->desc.cull != CullMode::Back ? 1 : 0;
        const VkPipeline pipeline = mPipelines.get(masked ? mMaskPipelines[twoSided][material->desc.albedoTexture ? 1 : 0]
                                                          : mPipeline[twoSided]);
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        gpu::DrawPush push{};
        push.emissiveColor.w = float(cascade);
        if (masked) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &material->set, 0, nullptr);
            push.baseColor = material->desc.baseColor;
            push.material.z = material->desc.alphaCutoff;
        }
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &mesh->vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, mesh->indexCount, b.count, 0, 0, b.firstInstance);
        submission.drawCalls++;
        submission.counts.calls++;
        submission.counts.items += b.count;
    }
}

} // namespace penumbra
