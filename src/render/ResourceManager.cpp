// SPDX-License-Identifier: MIT
#include "render/ResourceManager.h"

#include "render/PipelineCache.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace penumbra {
namespace {

// materialMaps() sets bit i for texture slot i of materialTextures().
static_assert(PENUMBRA_MAP_ALBEDO == 1 << 0 && PENUMBRA_MAP_NORMAL == 1 << 1 && PENUMBRA_MAP_METAL_ROUGHNESS == 1 << 2 &&
              PENUMBRA_MAP_EMISSIVE == 1 << 3 && PENUMBRA_MAP_OCCLUSION == 1 << 4 &&
              PENUMBRA_MAP_ALPHA_MASK == 1 << kMaterialTextureSlots);

VkCullModeFlags toVk(CullMode c) {
    switch (c) {
    case CullMode::None: return VK_CULL_MODE_NONE;
    case CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case CullMode::Back: return VK_CULL_MODE_BACK_BIT;
    }
    return VK_CULL_MODE_BACK_BIT;
}

PipelineKey specialized(PipelineKey key, const SceneConstants& c, const MaterialDesc& d) {
    key.specialization = sceneSpecialization(c, materialMaps(d));
    if (c.pass == MaterialPass::DepthOnly) {
        key.fragmentShader.clear();
        key.colorFormats.clear();
        key.alphaBlend = false;
        key.name += ".depth";
    } else if (c.pass == MaterialPass::GBuffer) {
        key.fragmentShader = "gbuffer.frag";
        key.colorFormats = {kGBufferFormat, kGBufferSurfaceFormat};
        key.alphaBlend = false;
        key.name += ".gbuffer";
    }
    if (c.depthPrepassed && key.depthWrite) {
        key.depthWrite = false;
        key.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    }
    return key;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

std::vector<uint32_t> sceneSpecialization(const SceneConstants& c, uint32_t maps) {
    return {c.debugView, c.pcfRadius,   c.shadows,       maps,
            c.lightMode, c.countLights, c.sunLit,        c.materialModel,
            c.energyCompensation, c.physicalSky, c.aerialPerspective, c.pcssBlockerSamples,
            c.pcssFilterSamples, c.ibl, c.cascades};
}

std::vector<BindingDesc> materialBindings() {
    std::vector<BindingDesc> bindings;
    for (uint32_t i = 0; i < kMaterialTextureSlots; ++i)
        bindings.push_back({i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    return bindings;
}

std::array<TextureHandle, kMaterialTextureSlots> materialTextures(const MaterialDesc& d) {
    return {d.albedoTexture, d.normalTexture, d.metalRoughnessTexture, d.emissiveTexture, d.occlusionTexture};
}

uint32_t materialMaps(const MaterialDesc& d) {
    uint32_t maps = 0;
    const auto textures = materialTextures(d);
    for (uint32_t i = 0; i < kMaterialTextureSlots; ++i)
        if (textures[i]) maps |= 1u << i;
    if (d.blend == BlendMode::Mask) maps |= PENUMBRA_MAP_ALPHA_MASK;
    return maps;
}

ResourceManager::ResourceManager(VulkanDevice& device, GpuResources& resources, FrameLoop& frames,
                                 PipelineCache& pipelines, VkDescriptorSetLayout materialLayout,
                                 VkPipelineLayout sceneLayout, VkFormat hdrFormat, VkFormat depthFormat)
    : mDevice(device), mResources(resources), mFrames(frames), mPipelines(pipelines), mMaterialLayout(materialLayout),
      mSceneLayout(sceneLayout), mHdrFormat(hdrFormat), mDepthFormat(depthFormat) {
    mSampler = penumbra::createSampler(device,
                             {.filter = VK_FILTER_LINEAR, .address = VK_SAMPLER_ADDRESS_MODE_REPEAT, .mipmaps = false},
                             "penumbra.sampler.material");
    mWhite = resources.createImage({.extent = {1, 1},
                                    .format = VK_FORMAT_R8G8B8A8_UNORM,
                                    .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                   "penumbra.texture.white");
    const uint8_t white[4] = {255, 255, 255, 255};
    resources.uploadImage(mWhite, white, sizeof(white));
}

ResourceManager::~ResourceManager() {
    VkDevice dev = mDevice.device();
    mMaterials.forEach([&](MaterialHandle, GpuMaterial& m) { vkDestroyDescriptorPool(dev, m.pool, nullptr); });
    mTextures.forEach([&](TextureHandle, GpuTexture& t) { mResources.destroyNow(t.image); });
    mBuffers.forEach([&](BufferHandle, GpuBuffer& b) { mResources.destroyNow(b); });
    mSamplers.forEach([&](SamplerHandle, VkSampler& s) { vkDestroySampler(dev, s, nullptr); });
    mMeshes.forEach([&](MeshHandle, GpuMesh& m) {
        mResources.destroyNow(m.vertices);
        mResources.destroyNow(m.indices);
    });
    mResources.destroyNow(mWhite);
    vkDestroySampler(dev, mSampler, nullptr);
}

Result<MeshHandle> ResourceManager::createMesh(const MeshData& data, const std::string& name) {
    if (data.vertices.empty() || data.indices.empty()) return Error{"mesh '" + name + "' has no triangles"};
    if (data.indices.size() % 3 != 0) return Error{"mesh '" + name + "': index count is not a multiple of 3"};
    for (uint32_t i : data.indices)
        if (i >= data.vertices.size())
            return Error{"mesh '" + name + "': index " + std::to_string(i) + " is out of range (" +
                         std::to_string(data.vertices.size()) + " vertices)"};
    for (const Vertex& v : data.vertices)
        if (!finite(v.position) || !finite(v.normal))
            return Error{"mesh '" + name + "' has a NaN or infinite vertex position or normal"};
    GpuMesh mesh;
    const VkDeviceSize vbytes = data.vertices.size() * sizeof(Vertex);
    const VkDeviceSize ibytes = data.indices.size() * sizeof(uint32_t);
    mesh.vertices = mResources.createBuffer(vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                            MemoryUsage::GpuOnly, "mesh." + name + ".vertices");
    mesh.indices = mResources.createBuffer(ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                           MemoryUsage::GpuOnly, "mesh." + name + ".indices");
    mResources.uploadBuffer(mesh.vertices, data.vertices.data(), vbytes);
    mResources.uploadBuffer(mesh.indices, data.indices.data(), ibytes);
    mesh.indexCount = static_cast<uint32_t>(data.indices.size());
    MeshData copy;
    copy.vertices = data.vertices;
    copy.computeBounds();
    mesh.boundsMin = copy.boundsMin;
    mesh.boundsMax = copy.boundsMax;
    return mMeshes.create(std::move(mesh));
}

void ResourceManager::destroy(MeshHandle h) {
    auto mesh = mMeshes.destroy(h);
    if (!mesh) return;
    mFrames.graveyard().buffers.push_back(mesh->vertices);
    mFrames.graveyard().buffers.push_back(mesh->indices);
}

Result<TextureHandle> ResourceManager::createTexture(const Image8& image, bool srgb, const std::string& name) {
    if (image.width == 0 || image.height == 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        return Error{"texture '" + name + "' has no pixels or a wrong pixel count"};
    GpuTexture tex;
    tex.image = mResources.createImage({.extent = {image.width, image.height},
                                        .format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                                        .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                       "texture." + name);
    mResources.uploadImage(tex.image, image.rgba.data(), image.rgba.size());
    return mTextures.create(std::move(tex));
}

namespace {

VkFormat toVk(TextureFormat f) {
    switch (f) {
    case TextureFormat::Rgba8Srgb: return VK_FORMAT_R8G8B8A8_SRGB;
    case TextureFormat::Rgba8Unorm: return VK_FORMAT_R8G8B8A8_UNORM;
    case TextureFormat::Rgba16Float: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case TextureFormat::Depth32: return VK_FORMAT_D32_SFLOAT;
    }
    return VK_FORMAT_R8G8B8A8_SRGB;
}

size_t texelBytes(TextureFormat f) { return f == TextureFormat::Rgba16Float ? 8 : 4; }

VkBufferUsageFlags toVk(BufferUsage u) {
    switch (u) {
    case BufferUsage::Vertex: return VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    case BufferUsage::Index: return VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    case BufferUsage::Uniform: return VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    case BufferUsage::Storage: return VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    case BufferUsage::Staging: return VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    }
    return 0;
}

} // namespace

Result<TextureHandle> ResourceManager::createTexture(const TextureDesc& d, const void* pixels, size_t bytes) {
    const bool depth = d.format == TextureFormat::Depth32;
    if (d.width == 0 || d.height == 0 || d.width > 16384 || d.height > 16384)
        return Error{"texture '" + d.name + "': size " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                     " is outside 1..16384"};
    if (d.cube && d.width != d.height) return Error{"texture '" + d.name + "': cube faces must be square"};
    if (d.depthAttachment && !depth) return Error{"texture '" + d.name + "': a depth attachment needs Depth32"};
    if (depth && pixels) return Error{"texture '" + d.name + "': depth textures cannot be uploaded"};
    const size_t expected = size_t(d.width) * d.height * texelBytes(d.format) * (d.cube ? 6 : 1);
    if (pixels && bytes != expected)
        return Error{"texture '" + d.name + "': " + std::to_string(bytes) + " bytes given, " + std::to_string(expected) +
                     " expected"};
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (d.colorAttachment) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (d.depthAttachment) usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (depth) usage &= ~VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    GpuTexture tex;
    tex.image = mResources.createImage({.extent = {d.width, d.height}, .format = toVk(d.format), .usage = usage,
                                        .cube = d.cube},
                                       "texture." + d.name);
    if (pixels) {
        mResources.uploadImage(tex.image, pixels, bytes);
    } else {
        // Defined layout for sampling even before anything is rendered into it.
        const VkImageLayout layout =
            depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        mResources.immediateSubmit([&](VkCommandBuffer cmd) {
            transitionImage(cmd, tex.image, VK_IMAGE_LAYOUT_UNDEFINED, layout, VK_PIPELINE_STAGE_2_NONE, 0,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        });
    }
    return mTextures.create(std::move(tex));
}

Result<BufferHandle> ResourceManager::createBuffer(const BufferDesc& d, const void* data) {
    if (d.size == 0 || d.size > (1ull << 31)) return Error{"buffer '" + d.name + "': size must be 1 byte .. 2 GiB"};
    const bool host = d.hostVisible || d.usage == BufferUsage::Staging;
    GpuBuffer b = mResources.createBuffer(d.size, toVk(d.usage) | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          host ? MemoryUsage::Upload : MemoryUsage::GpuOnly, "buffer." + d.name);
    if (data) {
        if (host) std::memcpy(b.mapped(), data, d.size);
        else mResources.uploadBuffer(b, data, d.size);
    }
    return mBuffers.create(b);
}

Status ResourceManager::updateBuffer(BufferHandle h, const void* data, uint64_t size, uint64_t offset) {
    const GpuBuffer* b = mBuffers.get(h);
    if (!b) return Error{"updateBuffer: stale or invalid buffer handle"};
    if (offset > b->size || size > b->size - offset)
        return Error{"updateBuffer: range " + std::to_string(offset) + "+" + std::to_string(size) + " exceeds " +
                     std::to_string(b->size) + " bytes"};
    if (b->mapped()) {
        // The caller must not write a range a frame in flight still reads (per-frame regions).
        std::memcpy(static_cast<char*>(b->mapped()) + offset, data, size);
    } else {
        mResources.uploadBuffer(*b, data, size, offset);
    }
    return {};
}

void ResourceManager::destroy(BufferHandle h) {
    if (auto b = mBuffers.destroy(h)) mFrames.graveyard().buffers.push_back(*b);
}

Result<SamplerHandle> ResourceManager::createSampler(const SamplerDescription& d) {
    const VkSamplerAddressMode address = d.address == SamplerAddress::Repeat        ? VK_SAMPLER_ADDRESS_MODE_REPEAT
                                         : d.address == SamplerAddress::ClampToEdge ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
                                                                                    : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    VkPhysicalDeviceFeatures features{};
    vkGetPhysicalDeviceFeatures(mDevice.physical(), &features);
    const float maxAniso = features.samplerAnisotropy ? mDevice.properties().limits.maxSamplerAnisotropy : 1.0f;
    VkSampler s = penumbra::createSampler(mDevice,
                                          {.filter = d.filter == SamplerFilter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST,
                                           .address = address,
                                           .compare = d.depthCompare,
                                           .anisotropy = std::clamp(d.anisotropy, 1.0f, std::max(1.0f, maxAniso))},
                                          "sampler." + d.name);
    return mSamplers.create(s);
}

void ResourceManager::destroy(SamplerHandle h) {
    if (auto s = mSamplers.destroy(h)) mFrames.graveyard().samplers.push_back(*s);
}

void ResourceManager::destroy(TextureHandle h) {
    auto tex = mTextures.destroy(h);
    if (tex) mFrames.graveyard().images.push_back(tex->image);
}

Result<MaterialHandle> ResourceManager::createMaterial(const MaterialDesc& desc) {
    static constexpr const char* kSlotNames[kMaterialTextureSlots] = {"albedo", "normal", "metal-roughness", "emissive",
                                                                       "occlusion"};
    const auto handles = materialTextures(desc);
    std::array<const GpuTexture*, kMaterialTextureSlots> textures{};
    for (uint32_t i = 0; i < kMaterialTextureSlots; ++i) {
        if (!handles[i]) continue;
        textures[i] = mTextures.get(handles[i]);
        if (!textures[i])
            return Error{"material '" + desc.name + "': its " + kSlotNames[i] + " texture handle is stale or invalid"};
    }
    PipelineKey key{.vertexShader = desc.vertexShader,
                    .fragmentShader = desc.fragmentShader,
                    .vertexInput = desc.vertexLayout == VertexLayout::Full ? VertexInput::Full : VertexInput::PositionOnly,
                    .cullMode = toVk(desc.cull),
                    .depthTest = desc.depthTest,
                    .depthWrite = desc.depthWrite,
                    .depthCompare = VK_COMPARE_OP_LESS,
                    .alphaBlend = desc.blend == BlendMode::Alpha,
                    .colorFormats = {mHdrFormat},
                    .depthFormat = mDepthFormat,
                    .layout = mSceneLayout,
                    .name = "pipeline.material." + desc.vertexShader + "+" + desc.fragmentShader};
    GpuMaterial m;
    m.desc = desc;
    m.key = key;
    // The G-buffer holds emission as a scale of the albedo, and neither blending nor cut-outs:
    // everything else is shaded forward after the deferred lighting.
    m.deferrable = desc.fragmentShader == "scene.frag" && desc.blend == BlendMode::Opaque &&
                   desc.emissiveColor == glm::vec3(0.0f);
    // Build the default variant now, so a shader error is reported when the material is created.
    const SceneConstants defaults;
    auto pipeline = mPipelines.acquire(specialized(key, defaults, desc));
    if (!pipeline) return Error{"material '" + desc.name + "': " + pipeline.error().message};
    m.variants.push_back({defaults, *pipeline});
    m.pool = createDescriptorPool(mDevice, materialBindings(), 1, "material." + desc.name + ".pool");
    m.set = allocateSet(mDevice, m.pool, mMaterialLayout, "material." + desc.name + ".set");
    for (uint32_t i = 0; i < kMaterialTextureSlots; ++i)
        writeImage(mDevice, m.set, i, textures[i] ? textures[i]->image.view : mWhite.view, mSampler);
    return mMaterials.create(std::move(m));
}

bool ResourceManager::texturesAlive(const MaterialDesc& desc) const {
    for (TextureHandle t : materialTextures(desc))
        if (t && !mTextures.get(t)) return false;
    return true;
}

Result<uint32_t> ResourceManager::pipelineFor(MaterialHandle h, const SceneConstants& constants) {
    GpuMaterial* m = mMaterials.get(h);
    if (!m) return Error{"stale material handle"};
    for (const auto& [c, id] : m->variants)
        if (c == constants) return id;
    auto id = mPipelines.acquire(specialized(m->key, constants, m->desc));
    if (!id) return id.error();
    m->variants.push_back({constants, *id});
    return *id;
}

void ResourceManager::destroy(MaterialHandle h) {
    auto m = mMaterials.destroy(h);
    if (m) mFrames.graveyard().descriptorPools.push_back(m->pool);
}

} // namespace penumbra
