// SPDX-License-Identifier: MIT
#include "render/passes/MaterialDrawer.h"

#include "render/PipelineCache.h"

#include "interop.h"

namespace penumbra {

BatchKey MaterialDrawer::key(const DrawItem& d) const {
    const GpuMaterial* material = mResources.material(d.material);
    return {.mesh = d.mesh.bits,
            .material = d.material.bits,
            .mergeable = mSubmission.instancing && material && material->desc.vertexShader == "scene.vert"};
}

void MaterialDrawer::drawAll(std::span<const DrawItem* const> items, bool regroup, const SceneConstants& deferrable,
                             const SceneConstants& other) {
    std::vector<BatchKey> keys;
    keys.reserve(items.size());
    for (const DrawItem* d : items) keys.push_back(key(*d));
    for (const DrawBatch& b : batchDraws(items, keys, regroup, mSubmission.instances)) {
        const GpuMaterial* m = mResources.material(b.item->material);
        draw(b, m && m->deferrable ? deferrable : other);
    }
}

bool MaterialDrawer::draw(const DrawBatch& b, const SceneConstants& constants) {
    const DrawItem& d = *b.item;
    const GpuMesh* mesh = mResources.mesh(d.mesh);
    const GpuMaterial* material = mResources.material(d.material);
    if (!mesh || !material) return false;
    if (!mResources.texturesAlive(material->desc)) return false;
    auto variant = mResources.pipelineFor(d.material, constants);
    if (!variant) return false;
    VkPipeline pipeline = mPipelines.get(*variant);
    if (pipeline != mBound) {
        vkCmdBindPipeline(mCmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        mBound = pipeline;
    }
    vkCmdBindDescriptorSets(mCmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mLayout, 1, 1, &material->set, 0, nullptr);
    const MaterialDesc& m = material->desc;
    gpu::DrawPush push{};
    push.model = d.world; // for vertex shaders other than scene.vert (a batch of one)
    push.baseColor = m.baseColor;
    push.material = {m.specularStrength, m.shininess, m.alphaCutoff, m.emissive};
    push.maps = {m.normalScale, m.metallic, m.roughness, m.occlusion};
    push.emissiveColor = glm::vec4(m.emissiveColor, m.occlusionStrength);
    vkCmdPushConstants(mCmd, mLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(mCmd, 0, 1, &mesh->vertices.buffer, &offset);
    vkCmdBindIndexBuffer(mCmd, mesh->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(mCmd, mesh->indexCount, b.count, 0, 0, b.firstInstance);
    mSubmission.drawCalls++;
    mSubmission.counts.calls++;
    mSubmission.counts.items += b.count;
    return true;
}

} // namespace penumbra
