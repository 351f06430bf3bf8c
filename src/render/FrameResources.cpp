// SPDX-License-Identifier: MIT
#include "render/FrameResources.h"

#include "render/DfgLut.h"

#include "render/ResourceManager.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"


#include <algorithm>
#include <string>
#include <vector>

namespace penumbra {
namespace {

constexpr VkShaderStageFlags kGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkShaderStageFlags kShading = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkShaderStageFlags kAll = kGraphics | VK_SHADER_STAGE_COMPUTE_BIT;
const std::vector<BindingDesc> kFrameBindings{
    {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kAll},
    {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading}, // the DFG LUT (brdf.glsl)
    {3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kGraphics},
    {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
    {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading}, // the shadow map's raw depth
    // Lights and grid are read as texels (lavapipe fetches texels with vector gathers, storage
    // buffer words one invocation at a time, with a branch each); the cull passes write the grid
    // as a storage buffer.
    {6, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kShading}, // point and spot lights
    {7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kShading},       // light grid (written)
    {8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kShading},       // light counters
    {9, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kShading}, // light grid (read)
    // The atmosphere (sky_luts.glsl): its uniforms, then the transmittance, multiple-scattering,
    // sky-view and aerial-perspective LUTs.
    {10, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kAll},
    {11, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {12, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {13, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {14, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {15, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading}, // the sky's irradiance on the ground (1x1)
    {16, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading}, // IBL: irradiance cube (ibl_lookup.glsl)
    {17, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading}, // IBL: prefiltered cube
    // Per-instance world matrices (instance.glsl): texels, for the same reason as the lights.
    {18, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
};
// Set 1 of the light compute passes: scene depth, the G-buffer targets, the HDR target.
// (deferred.frag reads the first three too).
const std::vector<BindingDesc> kComputeBindings{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kShading},
    {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
};
constexpr VkDeviceSize kCaptureBytes = 65536 * 16; // vertex positions the capture shaders may write
constexpr uint32_t kMinInstances = 1024;

} // namespace

FrameResources::FrameResources(VulkanDevice& device, GpuResources& resources) : mDevice(device), mResources(resources) {
    mFrameLayout = createSetLayout(device, kFrameBindings, "penumbra.layout.frame");
    mMaterialLayout = createSetLayout(device, materialBindings(), "penumbra.layout.material");
    mSceneLayout = createPipelineLayout(device, {mFrameLayout, mMaterialLayout}, {sizeof(gpu::DrawPush), kGraphics},
                                        "penumbra.pipelineLayout.scene");
    mComputeSetLayout = createSetLayout(device, kComputeBindings, "penumbra.layout.lightCompute");
    mComputeLayout = createPipelineLayout(device, {mFrameLayout, mComputeSetLayout}, {0, 0}, "penumbra.pipelineLayout.lightCompute");
    mPool = createDescriptorPool(device, kFrameBindings, kFramesInFlight, "penumbra.pool.frame");
    createDfgLut();
    mCapture = resources.createBuffer(kCaptureBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
                                      "penumbra.capture.positions");
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        PerFrame& f = mFrames[i];
        const std::string n = "penumbra.frame" + std::to_string(i);
        f.uniforms = resources.createBuffer(sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                            MemoryUsage::Upload, n + ".uniforms");
        f.set = allocateSet(device, mPool, mFrameLayout, n + ".set");
        writeUniformBuffer(device, f.set, 0, f.uniforms.buffer, sizeof(gpu::FrameUniforms));
        f.water = resources.createBuffer(sizeof(gpu::WaterUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                         MemoryUsage::Upload, n + ".water");
        writeUniformBuffer(device, f.set, 3, f.water.buffer, sizeof(gpu::WaterUniforms));
        f.atmosphere = resources.createBuffer(sizeof(gpu::AtmosphereUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                              MemoryUsage::Upload, n + ".atmosphere");
        writeUniformBuffer(device, f.set, 10, f.atmosphere.buffer, sizeof(gpu::AtmosphereUniforms));
        writeStorageBuffer(device, f.set, 4, mCapture.buffer, kCaptureBytes);
        writeImage(device, f.set, 2, mDfgLut.view, mDfgSampler);
        allocateInstances(i, kMinInstances);
    }
}

FrameResources::~FrameResources() {
    VkDevice dev = mDevice.device();
    for (PerFrame& f : mFrames) {
        mResources.destroyNow(f.uniforms);
        mResources.destroyNow(f.water);
        mResources.destroyNow(f.atmosphere);
        mResources.destroyNow(f.instances);
    }
    mResources.destroyNow(mCapture);
    mResources.destroyNow(mDfgLut);
    vkDestroySampler(dev, mDfgSampler, nullptr);
    vkDestroyDescriptorPool(dev, mPool, nullptr);
    vkDestroyPipelineLayout(dev, mSceneLayout, nullptr);
    vkDestroyPipelineLayout(dev, mComputeLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev, mComputeSetLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev, mFrameLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev, mMaterialLayout, nullptr);
}


void FrameResources::createDfgLut() {
    const DfgLut lut = computeDfgLut();
    std::vector<uint32_t> halves(lut.texels.size());
    for (size_t i = 0; i < halves.size(); ++i) halves[i] = glm::packHalf2x16(lut.texels[i]);
    mDfgLut = mResources.createImage({.extent = {uint32_t(lut.size), uint32_t(lut.size)},
                                      .format = VK_FORMAT_R16G16_SFLOAT,
                                      .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                     "penumbra.dfgLut");
    mResources.uploadImage(mDfgLut, halves.data(), halves.size() * sizeof(uint32_t));
    mDfgSampler = createSampler(mDevice, {.filter = VK_FILTER_LINEAR, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                                "penumbra.sampler.dfgLut");
}

void FrameResources::allocateInstances(uint32_t frame, uint32_t capacity) {
    PerFrame& f = mFrames[frame];
    mResources.destroyNow(f.instances);
    const std::string n = "penumbra.frame" + std::to_string(frame) + ".instances";
    f.instances = mResources.createBuffer(VkDeviceSize(capacity) * sizeof(glm::mat4), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                          MemoryUsage::Upload, n);
    mResources.createTexelView(f.instances, VK_FORMAT_R32G32B32A32_SFLOAT, n + ".texels");
    f.instanceCapacity = capacity;
    writeUniformTexelBuffer(mDevice, f.set, 18, f.instances.texelView);
}

uint32_t FrameResources::reserveInstances(uint32_t frame, uint64_t count) {
    const uint64_t limit = mDevice.properties().limits.maxTexelBufferElements / 4;
    const uint64_t wanted = std::min(count, limit);
    if (wanted > mFrames[frame].instanceCapacity) {
        uint64_t capacity = mFrames[frame].instanceCapacity;
        while (capacity < wanted) capacity *= 2;
        allocateInstances(frame, uint32_t(std::min(capacity, limit)));
    }
    return mFrames[frame].instanceCapacity;
}

glm::mat4* FrameResources::instances(uint32_t frame) const {
    return static_cast<glm::mat4*>(mFrames[frame].instances.mapped());
}

std::vector<glm::vec4> FrameResources::capturedPositions(size_t count) const {
    count = std::min<size_t>(count, kCaptureBytes / sizeof(glm::vec4));
    const auto* p = static_cast<const glm::vec4*>(mCapture.mapped());
    return std::vector<glm::vec4>(p, p + count);
}

void FrameResources::setShadowMap(VkImageView view, VkSampler compareSampler, VkSampler rawSampler) {
    for (PerFrame& f : mFrames) {
        writeImage(mDevice, f.set, 1, view, compareSampler, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
        writeImage(mDevice, f.set, 5, view, rawSampler, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    }
}

void FrameResources::setAtmosphereLuts(const std::array<VkImageView, 5>& views, VkSampler sampler) {
    for (PerFrame& f : mFrames)
        for (uint32_t i = 0; i < 5; ++i) writeImage(mDevice, f.set, 11 + i, views[i], sampler, VK_IMAGE_LAYOUT_GENERAL);
}

void FrameResources::setIbl(VkImageView irradiance, VkImageView prefiltered, VkSampler sampler) {
    for (PerFrame& f : mFrames) {
        writeImage(mDevice, f.set, 16, irradiance, sampler, VK_IMAGE_LAYOUT_GENERAL);
        writeImage(mDevice, f.set, 17, prefiltered, sampler, VK_IMAGE_LAYOUT_GENERAL);
    }
}

const std::vector<BindingDesc>& FrameResources::computeBindings() { return kComputeBindings; }

} // namespace penumbra
