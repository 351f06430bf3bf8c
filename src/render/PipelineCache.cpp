// SPDX-License-Identifier: MIT
#include "render/PipelineCache.h"

#include "render/shader/ShaderLibrary.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <sstream>

namespace penumbra {

std::string PipelineKey::id() const {
    std::ostringstream s;
    s << computeShader << '|' << vertexShader << '|' << fragmentShader << '|' << int(vertexInput) << '|' << cullMode << '|' << depthTest
      << depthWrite << '|' << int(depthCompare) << '|' << depthBias << alphaBlend << '|' << int(depthFormat) << '|'
      << reinterpret_cast<uintptr_t>(layout);
    for (VkFormat f : colorFormats) s << ',' << int(f);
    s << "|spec";
    for (uint32_t v : specialization) s << ',' << v;
    return s.str();
}

PipelineCache::PipelineCache(VulkanDevice& device, ShaderLibrary& shaders, FrameLoop& frames)
    : mDevice(device), mShaders(shaders), mFrames(frames) {}

PipelineCache::~PipelineCache() {
    for (Entry& e : mEntries)
        if (e.pipeline) vkDestroyPipeline(mDevice.device(), e.pipeline, nullptr);
}

Result<VkPipeline> PipelineCache::build(const PipelineKey& key) {
    if (!key.computeShader.empty()) {
        auto comp = mShaders.get(key.computeShader);
        if (!comp) return comp.error();
        return createComputePipeline(mDevice, **comp, key.layout, key.specialization, key.name);
    }
    auto vert = mShaders.get(key.vertexShader);
    if (!vert) return vert.error();
    const std::vector<uint32_t>* frag = nullptr;
    if (!key.fragmentShader.empty()) {
        auto f = mShaders.get(key.fragmentShader);
        if (!f) return f.error();
        frag = *f;
    }
    GraphicsPipelineDesc d{.vertexSpirv = *vert,
                           .fragmentSpirv = frag,
                           .layout = key.layout,
                           .vertexInput = key.vertexInput,
                           .cullMode = key.cullMode,
                           .depthTest = key.depthTest,
                           .depthWrite = key.depthWrite,
                           .depthCompare = key.depthCompare,
                           .depthBias = key.depthBias,
                           .alphaBlend = key.alphaBlend,
                           .colorFormats = key.colorFormats,
                           .depthFormat = key.depthFormat,
                           .specialization = key.specialization,
                           .name = key.name};
    return createGraphicsPipeline(mDevice, d);
}

Result<uint32_t> PipelineCache::acquire(const PipelineKey& key) {
    const std::string id = key.id();
    if (auto it = mById.find(id); it != mById.end()) return it->second;
    auto pipeline = build(key);
    if (!pipeline) return pipeline.error();
    const auto index = static_cast<uint32_t>(mEntries.size());
    mEntries.push_back({key, *pipeline});
    mById.emplace(id, index);
    return index;
}

uint32_t PipelineCache::acquireBuiltIn(const PipelineKey& key) {
    auto id = acquire(key);
    if (!id) vkCheckFailed(VK_ERROR_INITIALIZATION_FAILED, id.error().message.c_str(), __FILE__, __LINE__);
    return *id;
}

void PipelineCache::reload(const std::vector<std::string>& changed) {
    for (Entry& e : mEntries) {
        const bool uses = std::find(changed.begin(), changed.end(), e.key.computeShader) != changed.end() ||
                          std::find(changed.begin(), changed.end(), e.key.vertexShader) != changed.end() ||
                          std::find(changed.begin(), changed.end(), e.key.fragmentShader) != changed.end();
        if (!uses) continue;
        auto fresh = build(e.key);
        if (!fresh) {
            mDevice.log().error("shader", "pipeline " + e.key.name + " kept: " + fresh.error().message);
            continue;
        }
        mFrames.graveyard().pipelines.push_back(e.pipeline);
        e.pipeline = *fresh;
        mDevice.log().info("shader", "rebuilt pipeline " + e.key.name);
    }
}

} // namespace penumbra
