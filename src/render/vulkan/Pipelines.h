// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

class VulkanDevice;

enum class VertexInput : uint8_t { None, PositionOnly, Full };

// Everything a graphics pipeline for dynamic rendering depends on. Viewport, scissor and depth
// bias are always dynamic state.
struct GraphicsPipelineDesc {
    const std::vector<uint32_t>* vertexSpirv = nullptr;
    const std::vector<uint32_t>* fragmentSpirv = nullptr; // null: depth-only
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VertexInput vertexInput = VertexInput::Full;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthBias = false;
    bool alphaBlend = false;
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    // Values of specialization constants 0..n-1 (32-bit each), for every stage.
    std::vector<uint32_t> specialization;
    std::string name;
};

VkPipeline createGraphicsPipeline(VulkanDevice& device, const GraphicsPipelineDesc& desc);
// `specialization` as for graphics pipelines.
VkPipeline createComputePipeline(VulkanDevice& device, const std::vector<uint32_t>& spirv, VkPipelineLayout layout,
                                 const std::vector<uint32_t>& specialization, const std::string& name);
// Dynamic viewport and scissor covering the whole render area.
void setFullViewport(VkCommandBuffer cmd, VkExtent2D extent);
VkShaderModule createShaderModule(VulkanDevice& device, const std::vector<uint32_t>& spirv, const std::string& name);

struct PushRange {
    uint32_t size;
    VkShaderStageFlags stages;
};
VkPipelineLayout createPipelineLayout(VulkanDevice& device, const std::vector<VkDescriptorSetLayout>& sets,
                                      PushRange push, const std::string& name);

struct BindingDesc {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};
VkDescriptorSetLayout createSetLayout(VulkanDevice& device, const std::vector<BindingDesc>& bindings,
                                      const std::string& name);
// A pool sized for `sets` copies of the given bindings.
VkDescriptorPool createDescriptorPool(VulkanDevice& device, const std::vector<BindingDesc>& bindings, uint32_t sets,
                                      const std::string& name);
VkDescriptorSet allocateSet(VulkanDevice& device, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                            const std::string& name);
void writeImage(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler,
                VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
void writeStorageBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                        VkDeviceSize size);
void writeStorageImage(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkImageView view);
void writeUniformTexelBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBufferView view);
void writeUniformBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                        VkDeviceSize size);

struct SamplerDesc {
    VkFilter filter = VK_FILTER_LINEAR;
    VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    bool compare = false; // depth comparison (LESS_OR_EQUAL), for shadow maps
    bool mipmaps = false;
    float anisotropy = 1.0f;
};
VkSampler createSampler(VulkanDevice& device, const SamplerDesc& desc, const std::string& name);

} // namespace penumbra
