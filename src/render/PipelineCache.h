// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "render/vulkan/Pipelines.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace penumbra {

class FrameLoop;
class ShaderLibrary;
class VulkanDevice;

struct PipelineKey {
    std::string computeShader; // set: a compute pipeline (only layout, specialization and name matter)
    std::string vertexShader;
    std::string fragmentShader; // empty: depth-only
    VertexInput vertexInput = VertexInput::Full;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthBias = false;
    bool alphaBlend = false;
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<uint32_t> specialization; // constant_id i = specialization[i]
    std::string name;
    std::string id() const; // identity of the pipeline state (name excluded)
};

// Pipelines by state, shared by every material and pass that asks for the same state. Rebuilds
// the pipelines of edited shaders; when a rebuild fails the previous pipeline stays in use.
class PipelineCache {
public:
    PipelineCache(VulkanDevice& device, ShaderLibrary& shaders, FrameLoop& frames);
    ~PipelineCache();
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    Result<uint32_t> acquire(const PipelineKey& key);
    // For the passes' own pipelines: their shaders compiled at start-up, so a failure here is a
    // programmer error and aborts with the compiler's message.
    uint32_t acquireBuiltIn(const PipelineKey& key);
    VkPipeline get(uint32_t id) const { return mEntries[id].pipeline; }
    void reload(const std::vector<std::string>& changedShaders);
    size_t size() const { return mEntries.size(); }

private:
    struct Entry {
        PipelineKey key;
        VkPipeline pipeline = VK_NULL_HANDLE;
    };
    Result<VkPipeline> build(const PipelineKey& key);

    VulkanDevice& mDevice;
    ShaderLibrary& mShaders;
    FrameLoop& mFrames;
    std::vector<Entry> mEntries;
    std::unordered_map<std::string, uint32_t> mById;
};

} // namespace penumbra
