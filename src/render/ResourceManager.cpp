// SPDX-License-Identifier: MIT
#include "render/ResourceManager.h"

#include "render/PipelineCache.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/Pipelines.h"
#include "render/vulkan/VulkanDevice.h"

#include <cmath>

namespace penumbra {
namespace {

const std::vector<BindingDesc> kMaterialBindings{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};

VkCullModeFlags toVk(CullMode c) {
    switch (c) {
    case CullMode::None: return VK_CULL_MODE_NONE;
    case CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case CullMode::Back: return VK_CULL_MODE_BACK_BIT;
    }
    return VK_CULL_MODE_BACK_BIT;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

ResourceManager::ResourceManager(VulkanDevice& device, GpuResources& resources, FrameLoop& frames,
                                 PipelineCache& pipelines, VkDescriptorSetLayout materialLayout,
                                 VkPipelineLayout sceneLayout, VkFormat hdrFormat, VkFormat depthFormat)
    : mDevice(device), mResources(resources), mFrames(frames), mPipelines(pipelines), mMaterialLayout(materialLayout),
      mSceneLayout(sceneLayout), mHdrFormat(hdrFormat), mDepthFormat(depthFormat) {
    mSampler = createSampler(device,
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

void ResourceManager::destroy(TextureHandle h) {
    auto tex = mTextures.destroy(h);
    if (tex) mFrames.graveyard().images.push_back(tex->image);
}

Result<MaterialHandle> ResourceManager::createMaterial(const MaterialDesc& desc) {
    const GpuTexture* albedo = nullptr;
    if (desc.albedoTexture) {
        albedo = mTextures.get(desc.albedoTexture);
        if (!albedo) return Error{"material '" + desc.name + "': its albedo texture handle is stale or invalid"};
    }
    PipelineKey key{.vertexShader = desc.vertexShader,
                    .fragmentShader = desc.fragmentShader,
                    .vertexInput = VertexInput::Full,
                    .cullMode = toVk(desc.cull),
                    .depthTest = desc.depthTest,
                    .depthWrite = desc.depthWrite,
                    .depthCompare = VK_COMPARE_OP_LESS,
                    .alphaBlend = desc.blend == BlendMode::Alpha,
                    .colorFormats = {mHdrFormat},
                    .depthFormat = mDepthFormat,
                    .layout = mSceneLayout,
                    .name = "pipeline.material." + desc.vertexShader + "+" + desc.fragmentShader};
    auto pipeline = mPipelines.acquire(key);
    if (!pipeline) return Error{"material '" + desc.name + "': " + pipeline.error().message};
    GpuMaterial m;
    m.desc = desc;
    m.pipeline = *pipeline;
    m.pool = createDescriptorPool(mDevice, kMaterialBindings, 1, "material." + desc.name + ".pool");
    m.set = allocateSet(mDevice, m.pool, mMaterialLayout, "material." + desc.name + ".set");
    writeImage(mDevice, m.set, 0, albedo ? albedo->image.view : mWhite.view, mSampler);
    return mMaterials.create(std::move(m));
}

void ResourceManager::destroy(MaterialHandle h) {
    auto m = mMaterials.destroy(h);
    if (m) mFrames.graveyard().descriptorPools.push_back(m->pool);
}

} // namespace penumbra
