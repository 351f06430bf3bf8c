// SPDX-License-Identifier: MIT
#include "render/passes/post/ToneMapEffect.h"

#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>

namespace penumbra {
namespace {

const std::vector<BindingDesc> kBindings{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
};

} // namespace

ToneMapEffect::ToneMapEffect(VulkanDevice& device, PipelineCache& pipelines) : mDevice(device), mPipelines(pipelines) {
    mSetLayout = createSetLayout(device, kBindings, "penumbra.layout.post");
    mLayout = createPipelineLayout(device, {mSetLayout}, {sizeof(gpu::PostPush), VK_SHADER_STAGE_FRAGMENT_BIT},
                                   "penumbra.pipelineLayout.post");
    mPool = createDescriptorPool(device, kBindings, kFramesInFlight, "penumbra.post.pool");
    for (VkDescriptorSet& set : mSets) set = allocateSet(device, mPool, mSetLayout, "penumbra.post.set");
    mSampler = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.sampler.post");
}

ToneMapEffect::~ToneMapEffect() {
    vkDestroySampler(mDevice.device(), mSampler, nullptr);
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    vkDestroyPipelineLayout(mDevice.device(), mLayout, nullptr);
    vkDestroyDescriptorSetLayout(mDevice.device(), mSetLayout, nullptr);
}

uint32_t ToneMapEffect::pipeline(VkFormat format, const std::vector<uint32_t>& spec) {
    std::string variant = std::to_string(int(format));
    for (uint32_t v : spec) variant += "," + std::to_string(v);
    auto found = std::find_if(mVariants.begin(), mVariants.end(), [&](const auto& e) { return e.first == variant; });
    if (found != mVariants.end()) return found->second;
    PipelineKey key{.vertexShader = "fullscreen.vert",
                    .fragmentShader = "post.frag",
                    .vertexInput = VertexInput::None,
                    .cullMode = VK_CULL_MODE_NONE,
                    .depthTest = false,
                    .depthWrite = false,
                    .colorFormats = {format},
                    .layout = mLayout,
                    .specialization = spec,
                    .name = "pipeline.post"};
    mVariants.emplace_back(variant, mPipelines.acquireBuiltIn(key));
    return mVariants.back().second;
}

void ToneMapEffect::declare(PostFrame& f) {
    const PostSettings& settings = f.settings.post;
    const bool grading = settings.hueShiftDeg != 0.0f || settings.saturation != 1.0f || settings.value != 1.0f;
    const std::vector<uint32_t> spec{uint32_t(std::clamp(settings.toneMapper, 0, 4)), grading ? 1u : 0u,
                                     settings.nanView ? 1u : 0u, f.autoExposure ? 1u : 0u};
    const uint32_t id = pipeline(f.targetFormat, spec);
    gpu::PostPush push{};
    push.params = {f.exposureScale, float(settings.toneMapper), settings.whitePoint, settings.nanView ? 1.0f : 0.0f};
    push.grading = {settings.hueShiftDeg / 360.0f, settings.saturation, settings.value, grading ? 1.0f : 0.0f};
    const VkDescriptorSet set = mSets[f.frameIndex];
    const FrameGraph::Id hdr = f.hdr, target = f.target;
    const VkBuffer exposure = f.exposureBuffer;
    f.graph.addPass("tonemap",
                    {{hdr, GraphAccess::SampledFragment},
                     {f.exposureState, GraphAccess::StorageReadFragment},
                     {target, GraphAccess::ColorWrite}},
                    [this, id, push, set, hdr, target, exposure](VkCommandBuffer cmd, const FrameGraph& g) {
                        writeImage(mDevice, set, 0, g.image(hdr).view, mSampler);
                        writeStorageBuffer(mDevice, set, 1, exposure, VK_WHOLE_SIZE);
                        const GraphImage& out = g.image(target);
                        VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                                        .imageView = out.view,
                                                        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                                        .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                                        .storeOp = VK_ATTACHMENT_STORE_OP_STORE};
                        VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                           .renderArea = {{0, 0}, out.extent},
                                           .layerCount = 1,
                                           .colorAttachmentCount = 1,
                                           .pColorAttachments = &color};
                        vkCmdBeginRendering(cmd, &ri);
                        setFullViewport(cmd, out.extent);
                        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipelines.get(id));
                        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mLayout, 0, 1, &set, 0, nullptr);
                        vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
                        vkCmdDraw(cmd, 3, 1, 0, 0);
                        vkCmdEndRendering(cmd);
                    });
}

} // namespace penumbra
