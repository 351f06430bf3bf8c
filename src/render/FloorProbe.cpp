// SPDX-License-Identifier: MIT
#include "render/FloorProbe.h"

#include "penumbra/core/MeshData.h"
#include "render/PipelineCache.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

namespace penumbra {
namespace {

constexpr uint32_t kTextureSize = 2048; // as the default shadow map
constexpr VkFormat kColourFormats[] = {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM};

struct Push {
    glm::mat4 transform{1.0f};
    glm::vec4 colour{0.25f, 0.5f, 0.75f, 1.0f};
    glm::vec4 params{0.0f}; // x: layer depth step, yz: texel size, w: 0
};

bool isDepthTarget(const FloorCase& c) {
    return c.kind == FloorKind::Vertices || c.kind == FloorKind::Triangles || c.kind == FloorKind::CulledTriangles ||
           c.kind == FloorKind::DepthLayers || c.kind == FloorKind::Draws;
}

VkFormat depthFormat(const FloorCase& c) {
    return c.kind == FloorKind::DepthLayers && c.format == FloorFormat::D32 ? VK_FORMAT_D32_SFLOAT : VK_FORMAT_D16_UNORM;
}

VkFormat colourFormat(const FloorCase& c) {
    if (c.kind == FloorKind::Fetches) return VK_FORMAT_R8G8B8A8_UNORM;
    return c.format == FloorFormat::Rgba16f ? VK_FORMAT_R16G16B16A16_SFLOAT : VK_FORMAT_R8G8B8A8_UNORM;
}

} // namespace

FloorProbe::FloorProbe(VulkanDevice& device, GpuResources& resources, PipelineCache& pipelines)
    : mDevice(device), mResources(resources), mPipelines(pipelines) {
    const std::vector<BindingDesc> bindings{{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                                            {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    mSetLayout = createSetLayout(device, bindings, "penumbra.floor.setLayout");
    mLayout = createPipelineLayout(device, {mSetLayout},
                                   {sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                                   "penumbra.floor.layout");
    mPool = createDescriptorPool(device, bindings, 2, "penumbra.floor.pool");
    mSampler = createSampler(device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                             "penumbra.floor.sampler");
    mCompareSampler = createSampler(
        device, {.filter = VK_FILTER_NEAREST, .address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, .compare = true},
        "penumbra.floor.compareSampler");
}

FloorProbe::~FloorProbe() {
    for (auto& [key, image] : mTargets) mResources.destroyNow(image);
    for (auto& [key, buffer] : mVertices) mResources.destroyNow(buffer);
    for (GpuImage& t : mTextures) mResources.destroyNow(t);
    vkDestroySampler(mDevice.device(), mSampler, nullptr);
    vkDestroySampler(mDevice.device(), mCompareSampler, nullptr);
    vkDestroyDescriptorPool(mDevice.device(), mPool, nullptr);
    vkDestroyPipelineLayout(mDevice.device(), mLayout, nullptr);
    vkDestroyDescriptorSetLayout(mDevice.device(), mSetLayout, nullptr);
}

GpuImage& FloorProbe::target(VkFormat format, uint32_t width, uint32_t height, bool depth) {
    const std::string key = std::to_string(int(format)) + ":" + std::to_string(width) + "x" + std::to_string(height);
    auto found = mTargets.find(key);
    if (found != mTargets.end()) return found->second;
    GpuImage image = mResources.createImage(
        {.extent = {width, height},
         .format = format,
         .usage = depth ? VkImageUsageFlags(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)
                        : VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)},
        "penumbra.floor.target." + key);
    // Kept in the attachment layout between cases, so that LoadColor reads defined contents.
    mResources.immediateSubmit([&](VkCommandBuffer cmd) {
        transitionImage(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED,
                        depth ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, 0);
    });
    return mTargets.emplace(key, image).first->second;
}

const GpuBuffer& FloorProbe::vertices(FloorKind kind, uint32_t count, uint32_t width, uint32_t height) {
    const std::string key = std::to_string(int(kind)) + ":" + std::to_string(count) + ":" + std::to_string(width) +
                            "x" + std::to_string(height);
    auto found = mVertices.find(key);
    if (found != mVertices.end()) return found->second;
    std::vector<Vertex> v;
    if (kind == FloorKind::Vertices) {
        v.resize(size_t(count / 3) * 3); // all at one point: every triangle is degenerate
        for (Vertex& x : v) x.position = {0.0f, 0.0f, 0.5f};
    } else {
        // Triangle k covers the centre of one pixel of a grid spread over the target; legs of
        // 1.5 pixels. Facing the camera (counter-clockwise on screen) or, culled, away from it.
        const double area = double(width) * height;
        const uint32_t stride = std::max(1u, uint32_t(std::floor(std::sqrt(area / std::max(count, 1u)))));
        const uint32_t perRow = std::max(1u, width / stride), rows = std::max(1u, height / stride);
        auto ndc = [&](float px, float py) { return glm::vec3(2.0f * px / float(width) - 1.0f, 2.0f * py / float(height) - 1.0f, 0.5f); };
        v.reserve(size_t(count) * 3);
        for (uint32_t k = 0; k < count; ++k) {
            const uint32_t cell = k % (perRow * rows);
            const float x = float((cell % perRow) * stride), y = float((cell / perRow) * stride);
            const glm::vec3 a = ndc(x, y), b = ndc(x + 1.5f, y), c = ndc(x, y + 1.5f);
            // a, b, c winds counter-clockwise in the pipelines' convention (front-facing). (An
            // initializer_list chosen by ?: would dangle: its array dies with the full-expression.)
            const bool front = kind == FloorKind::Triangles;
            const std::array<glm::vec3, 3> corners{a, front ? b : c, front ? c : b};
            for (const glm::vec3& p : corners) {
                Vertex vx;
                vx.position = p;
                v.push_back(vx);
            }
        }
    }
    const VkDeviceSize bytes = std::max<VkDeviceSize>(v.size() * sizeof(Vertex), sizeof(Vertex));
    GpuBuffer buffer = mResources.createBuffer(bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               MemoryUsage::GpuOnly, "penumbra.floor.vertices." + key);
    if (!v.empty()) mResources.uploadBuffer(buffer, v.data(), v.size() * sizeof(Vertex));
    return mVertices.emplace(key, buffer).first->second;
}

uint32_t FloorProbe::pipeline(const FloorCase& c, VkFormat colour, VkFormat depth) {
    PipelineKey key{.layout = mLayout, .name = "pipeline.floor"};
    switch (c.kind) {
    case FloorKind::Vertices:
    case FloorKind::Triangles:
    case FloorKind::CulledTriangles:
    case FloorKind::Draws: {
        const bool full = c.kind == FloorKind::Vertices && c.format == FloorFormat::FullVertex;
        key.vertexShader = full ? "floor_full.vert" : "floor.vert";
        key.vertexInput = full ? VertexInput::Full : VertexInput::PositionOnly;
        key.cullMode = c.kind == FloorKind::Vertices ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
        key.depthFormat = depth;
        break;
    }
    case FloorKind::DepthLayers:
        key.vertexShader = "floor_layers.vert";
        key.vertexInput = VertexInput::None;
        key.cullMode = VK_CULL_MODE_NONE;
        key.depthFormat = depth;
        break;
    case FloorKind::ColorLayers:
    case FloorKind::LoadColor:
    case FloorKind::Fetches:
        key.vertexShader = "floor_layers.vert";
        key.fragmentShader = c.kind == FloorKind::Fetches ? "floor_fetch.frag" : "floor_flat.frag";
        key.vertexInput = VertexInput::None;
        key.cullMode = VK_CULL_MODE_NONE;
        key.depthTest = false;
        key.depthWrite = false;
        key.colorFormats = {colour};
        if (c.kind == FloorKind::Fetches) key.specialization = {c.count, c.format == FloorFormat::D16 ? 1u : 0u};
        break;
    }
    const std::string id = key.id();
    auto found = mPipelineIds.find(id);
    if (found != mPipelineIds.end()) return found->second;
    const uint32_t p = mPipelines.acquireBuiltIn(key);
    mPipelineIds.emplace(id, p);
    return p;
}

Status FloorProbe::prepare(const FloorCase& c) {
    if (c.width == 0 || c.height == 0 || c.width > 8192 || c.height > 8192) return Error{"floor: target size out of range"};
    if (c.kind == FloorKind::Fetches && (c.count > 64 || (c.format != FloorFormat::D16 && c.format != FloorFormat::Rgba16f &&
                                                           c.format != FloorFormat::Rgba8)))
        return Error{"floor: fetches need 0..64 reads of a D16, RGBA16F or RGBA8 texture"};
    if (c.kind == FloorKind::Fetches && !mTextures[0].image) {
        const VkFormat formats[3] = {kColourFormats[0], kColourFormats[1], VK_FORMAT_D16_UNORM};
        for (int i = 0; i < 3; ++i) {
            mTextures[i] = mResources.createImage({.extent = {kTextureSize, kTextureSize},
                                                   .format = formats[i],
                                                   .usage = i == 2 ? VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT |
                                                                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)
                                                                   : VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT)},
                                                  "penumbra.floor.texture" + std::to_string(i));
            const VkImageLayout layout =
                i == 2 ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            mResources.immediateSubmit([&](VkCommandBuffer cmd) {
                transitionImage(cmd, mTextures[i], VK_IMAGE_LAYOUT_UNDEFINED, layout, VK_PIPELINE_STAGE_2_NONE, 0,
                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
            });
        }
        for (int s = 0; s < 2; ++s) {
            mSets[s] = allocateSet(mDevice, mPool, mSetLayout, "penumbra.floor.set" + std::to_string(s));
            writeImage(mDevice, mSets[s], 0, mTextures[s].view, mSampler);
            writeImage(mDevice, mSets[s], 1, mTextures[2].view, mCompareSampler,
                       VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
        }
    }
    const bool depth = isDepthTarget(c);
    target(depth ? depthFormat(c) : colourFormat(c), c.width, c.height, depth);
    if (c.kind == FloorKind::Vertices || c.kind == FloorKind::Triangles || c.kind == FloorKind::CulledTriangles)
        vertices(c.kind, c.count, c.width, c.height);
    if (c.kind == FloorKind::Draws) vertices(FloorKind::Triangles, 1, c.width, c.height);
    pipeline(c, colourFormat(c), depthFormat(c));
    return {};
}

void FloorProbe::record(VkCommandBuffer cmd, const FloorCase& c) {
    const bool depth = isDepthTarget(c);
    GpuImage& image = target(depth ? depthFormat(c) : colourFormat(c), c.width, c.height, depth);
    const VkImageLayout layout = depth ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const VkPipelineStageFlags2 stages = depth ? VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT
                                               : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkAccessFlags2 access = depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT
                                        : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
    transitionImage(cmd, image, layout, layout, stages, access, stages, access);
    VkRenderingAttachmentInfo attachment{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                         .imageView = image.view,
                                         .imageLayout = layout,
                                         .loadOp = depth ? VK_ATTACHMENT_LOAD_OP_CLEAR
                                                   : c.kind == FloorKind::LoadColor ? VK_ATTACHMENT_LOAD_OP_LOAD
                                                                                    : VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                         .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                         .clearValue = {.depthStencil = {1.0f, 0}}};
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = {{0, 0}, {c.width, c.height}},
                       .layerCount = 1,
                       .colorAttachmentCount = depth ? 0u : 1u,
                       .pColorAttachments = depth ? nullptr : &attachment,
                       .pDepthAttachment = depth ? &attachment : nullptr};
    vkCmdBeginRendering(cmd, &ri);
    setFullViewport(cmd, {c.width, c.height});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipelines.get(pipeline(c, colourFormat(c), depthFormat(c))));
    Push push;
    push.params = {1.0f / float(c.count + 2), 1.0f / float(kTextureSize), 1.0f / float(kTextureSize), 0.0f};
    vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
    if (c.kind == FloorKind::Fetches)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mLayout, 0, 1,
                                &mSets[c.format == FloorFormat::Rgba8 ? 1 : 0], 0, nullptr);
    switch (c.kind) {
    case FloorKind::Vertices:
    case FloorKind::Triangles:
    case FloorKind::CulledTriangles: {
        const GpuBuffer& vb = vertices(c.kind, c.count, c.width, c.height);
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb.buffer, &offset);
        const uint32_t n = c.kind == FloorKind::Vertices ? c.count / 3 * 3 : c.count * 3;
        if (n > 0) vkCmdDraw(cmd, n, 1, 0, 0);
        break;
    }
    case FloorKind::Draws: {
        const GpuBuffer& vb = vertices(FloorKind::Triangles, 1, c.width, c.height);
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb.buffer, &offset);
        for (uint32_t i = 0; i < c.count; ++i) {
            push.colour.x = float(i); // as the engine pushes each draw's own constants
            vkCmdPushConstants(cmd, mLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                               &push);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        }
        break;
    }
    case FloorKind::DepthLayers:
    case FloorKind::ColorLayers: vkCmdDraw(cmd, 3, c.count, 0, 0); break;
    case FloorKind::Fetches:
    case FloorKind::LoadColor: vkCmdDraw(cmd, 3, 1, 0, 0); break;
    }
    vkCmdEndRendering(cmd);
}

} // namespace penumbra
