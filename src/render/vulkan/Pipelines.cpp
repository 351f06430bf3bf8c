// SPDX-License-Identifier: MIT
#include "render/vulkan/Pipelines.h"

#include "penumbra/core/MeshData.h"
#include "render/vulkan/VulkanDevice.h"

#include <array>
#include <map>

namespace penumbra {

VkShaderModule createShaderModule(VulkanDevice& device, const std::vector<uint32_t>& spirv, const std::string& name) {
    VkShaderModuleCreateInfo ci{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                .codeSize = spirv.size() * sizeof(uint32_t),
                                .pCode = spirv.data()};
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(device.device(), &ci, nullptr, &module));
    device.setName(module, VK_OBJECT_TYPE_SHADER_MODULE, name);
    return module;
}

VkPipeline createGraphicsPipeline(VulkanDevice& device, const GraphicsPipelineDesc& d) {
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < d.specialization.size(); ++i) entries.push_back({i, i * 4u, 4u});
    const VkSpecializationInfo spec{.mapEntryCount = static_cast<uint32_t>(entries.size()),
                                    .pMapEntries = entries.data(),
                                    .dataSize = d.specialization.size() * 4,
                                    .pData = d.specialization.data()};
    const VkSpecializationInfo* specPtr = entries.empty() ? nullptr : &spec;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    VkShaderModule vert = createShaderModule(device, *d.vertexSpirv, d.name + ".vert");
    stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                      .stage = VK_SHADER_STAGE_VERTEX_BIT,
                      .module = vert,
                      .pName = "main",
                      .pSpecializationInfo = specPtr});
    VkShaderModule frag = VK_NULL_HANDLE;
    if (d.fragmentSpirv) {
        frag = createShaderModule(device, *d.fragmentSpirv, d.name + ".frag");
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                          .module = frag,
                          .pName = "main",
                          .pSpecializationInfo = specPtr});
    }

    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    std::array<VkVertexInputAttributeDescription, 4> attrs{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
        {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
    }};
    VkPipelineVertexInputStateCreateInfo vi{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (d.vertexInput != VertexInput::None) {
        vi.vertexBindingDescriptionCount = 1;
        vi.pVertexBindingDescriptions = &binding;
        vi.vertexAttributeDescriptionCount = d.vertexInput == VertexInput::Full ? 4u : 1u;
        vi.pVertexAttributeDescriptions = attrs.data();
    }
    VkPipelineInputAssemblyStateCreateInfo ia{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                              .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    VkPipelineViewportStateCreateInfo vp{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                         .viewportCount = 1,
                                         .scissorCount = 1};
    // Projections flip Y, so counter-clockwise model faces stay counter-clockwise on screen.
    VkPipelineRasterizationStateCreateInfo rs{.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
                                              .polygonMode = VK_POLYGON_MODE_FILL,
                                              .cullMode = d.cullMode,
                                              .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                                              .depthBiasEnable = d.depthBias ? VK_TRUE : VK_FALSE,
                                              .lineWidth = 1.0f};
    VkPipelineMultisampleStateCreateInfo ms{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                            .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    VkPipelineDepthStencilStateCreateInfo ds{.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
                                             .depthTestEnable = d.depthTest ? VK_TRUE : VK_FALSE,
                                             .depthWriteEnable = d.depthWrite ? VK_TRUE : VK_FALSE,
                                             .depthCompareOp = d.depthCompare};
    std::vector<VkPipelineColorBlendAttachmentState> blends(d.colorFormats.size());
    for (auto& b : blends) {
        b = {.blendEnable = d.alphaBlend ? VK_TRUE : VK_FALSE,
             .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
             .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
             .colorBlendOp = VK_BLEND_OP_ADD,
             .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
             .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
             .alphaBlendOp = VK_BLEND_OP_ADD,
             .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                               VK_COLOR_COMPONENT_A_BIT};
    }
    VkPipelineColorBlendStateCreateInfo cb{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                           .attachmentCount = static_cast<uint32_t>(blends.size()),
                                           .pAttachments = blends.data()};
    std::array<VkDynamicState, 3> dynamic{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_DEPTH_BIAS};
    VkPipelineDynamicStateCreateInfo dyn{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                         .dynamicStateCount = d.depthBias ? 3u : 2u,
                                         .pDynamicStates = dynamic.data()};
    VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                            .colorAttachmentCount = static_cast<uint32_t>(d.colorFormats.size()),
                                            .pColorAttachmentFormats = d.colorFormats.data(),
                                            .depthAttachmentFormat = d.depthFormat};
    VkGraphicsPipelineCreateInfo ci{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                    .pNext = &rendering,
                                    .stageCount = static_cast<uint32_t>(stages.size()),
                                    .pStages = stages.data(),
                                    .pVertexInputState = &vi,
                                    .pInputAssemblyState = &ia,
                                    .pViewportState = &vp,
                                    .pRasterizationState = &rs,
                                    .pMultisampleState = &ms,
                                    .pDepthStencilState = &ds,
                                    .pColorBlendState = &cb,
                                    .pDynamicState = &dyn,
                                    .layout = d.layout};
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(device.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline));
    device.setName(pipeline, VK_OBJECT_TYPE_PIPELINE, d.name);
    vkDestroyShaderModule(device.device(), vert, nullptr);
    if (frag) vkDestroyShaderModule(device.device(), frag, nullptr);
    return pipeline;
}

VkPipeline createComputePipeline(VulkanDevice& device, const std::vector<uint32_t>& spirv, VkPipelineLayout layout,
                                 const std::vector<uint32_t>& specialization, const std::string& name) {
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < specialization.size(); ++i) entries.push_back({i, i * 4u, 4u});
    const VkSpecializationInfo spec{.mapEntryCount = static_cast<uint32_t>(entries.size()),
                                    .pMapEntries = entries.data(),
                                    .dataSize = specialization.size() * 4,
                                    .pData = specialization.data()};
    VkShaderModule module = createShaderModule(device, spirv, name + ".comp");
    VkComputePipelineCreateInfo ci{.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
                                   .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                             .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                                             .module = module,
                                             .pName = "main",
                                             .pSpecializationInfo = entries.empty() ? nullptr : &spec},
                                   .layout = layout};
    VkPipeline pipeline;
    VK_CHECK(vkCreateComputePipelines(device.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline));
    device.setName(pipeline, VK_OBJECT_TYPE_PIPELINE, name);
    vkDestroyShaderModule(device.device(), module, nullptr);
    return pipeline;
}

void setFullViewport(VkCommandBuffer cmd, VkExtent2D extent) {
    const VkViewport vp{0, 0, float(extent.width), float(extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

VkPipelineLayout createPipelineLayout(VulkanDevice& device, const std::vector<VkDescriptorSetLayout>& sets,
                                      PushRange push, const std::string& name) {
    VkPushConstantRange range{push.stages, 0, push.size};
    VkPipelineLayoutCreateInfo ci{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                  .setLayoutCount = static_cast<uint32_t>(sets.size()),
                                  .pSetLayouts = sets.data(),
                                  .pushConstantRangeCount = push.size ? 1u : 0u,
                                  .pPushConstantRanges = &range};
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(device.device(), &ci, nullptr, &layout));
    device.setName(layout, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name);
    return layout;
}

VkDescriptorSetLayout createSetLayout(VulkanDevice& device, const std::vector<BindingDesc>& bindings,
                                      const std::string& name) {
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const auto& x : bindings) b.push_back({x.binding, x.type, 1, x.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo ci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                       .bindingCount = static_cast<uint32_t>(b.size()),
                                       .pBindings = b.data()};
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device.device(), &ci, nullptr, &layout));
    device.setName(layout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name);
    return layout;
}

VkDescriptorPool createDescriptorPool(VulkanDevice& device, const std::vector<BindingDesc>& bindings, uint32_t sets,
                                      const std::string& name) {
    std::map<VkDescriptorType, uint32_t> counts;
    for (const auto& b : bindings) counts[b.type] += sets;
    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [type, n] : counts) sizes.push_back({type, n});
    VkDescriptorPoolCreateInfo ci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                  .maxSets = sets,
                                  .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                  .pPoolSizes = sizes.data()};
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device.device(), &ci, nullptr, &pool));
    device.setName(pool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, name);
    return pool;
}

VkDescriptorSet allocateSet(VulkanDevice& device, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                            const std::string& name) {
    VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                   .descriptorPool = pool,
                                   .descriptorSetCount = 1,
                                   .pSetLayouts = &layout};
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(device.device(), &ai, &set));
    device.setName(set, VK_OBJECT_TYPE_DESCRIPTOR_SET, name);
    return set;
}

namespace {
void writeImageDescriptor(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkDescriptorImageInfo info,
                          VkDescriptorType type) {
    VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                           .dstSet = set,
                           .dstBinding = binding,
                           .descriptorCount = 1,
                           .descriptorType = type,
                           .pImageInfo = &info};
    vkUpdateDescriptorSets(device.device(), 1, &w, 0, nullptr);
}
} // namespace

void writeImage(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler,
                VkImageLayout layout) {
    writeImageDescriptor(device, set, binding, {sampler, view, layout}, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
}

void writeStorageImage(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkImageView view) {
    writeImageDescriptor(device, set, binding, {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL},
                         VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
}

namespace {
void writeBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize size,
                 VkDescriptorType type) {
    VkDescriptorBufferInfo info{buffer, 0, size};
    VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                           .dstSet = set,
                           .dstBinding = binding,
                           .descriptorCount = 1,
                           .descriptorType = type,
                           .pBufferInfo = &info};
    vkUpdateDescriptorSets(device.device(), 1, &w, 0, nullptr);
}
} // namespace

void writeUniformBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                        VkDeviceSize size) {
    writeBuffer(device, set, binding, buffer, size, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
}

void writeUniformTexelBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBufferView view) {
    const VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                 .dstSet = set,
                                 .dstBinding = binding,
                                 .descriptorCount = 1,
                                 .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                 .pTexelBufferView = &view};
    vkUpdateDescriptorSets(device.device(), 1, &w, 0, nullptr);
}

void writeStorageBuffer(VulkanDevice& device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                        VkDeviceSize size) {
    writeBuffer(device, set, binding, buffer, size, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
}

VkSampler createSampler(VulkanDevice& device, const SamplerDesc& d, const std::string& name) {
    VkSamplerCreateInfo ci{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                           .magFilter = d.filter,
                           .minFilter = d.filter,
                           .mipmapMode = d.filter == VK_FILTER_LINEAR && d.mipmaps ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                                                  : VK_SAMPLER_MIPMAP_MODE_NEAREST,
                           .addressModeU = d.address,
                           .addressModeV = d.address,
                           .addressModeW = d.address,
                           .anisotropyEnable = d.anisotropy > 1.0f ? VK_TRUE : VK_FALSE,
                           .maxAnisotropy = d.anisotropy,
                           .compareEnable = d.compare ? VK_TRUE : VK_FALSE,
                           .compareOp = VK_COMPARE_OP_LESS_OR_EQUAL,
                           .minLod = 0.0f,
                           .maxLod = d.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f,
                           .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE};
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(device.device(), &ci, nullptr, &sampler));
    device.setName(sampler, VK_OBJECT_TYPE_SAMPLER, name);
    return sampler;
}

} // namespace penumbra
