// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/HandlePool.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/MeshData.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/Material.h"
#include "penumbra/render/ResourceTypes.h"
#include "render/vulkan/GpuResources.h"

#include <string>

namespace penumbra {

class FrameLoop;
class PipelineCache;
class VulkanDevice;

struct GpuMesh {
    GpuBuffer vertices;
    GpuBuffer indices;
    uint32_t indexCount = 0;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

struct GpuTexture {
    GpuImage image;
};

struct GpuMaterial {
    MaterialDesc desc;
    uint32_t pipeline = 0;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
};

// Typed pools of meshes, textures and materials. Destroying frees the handle at once and defers
// the Vulkan objects to the frame loop's deletion list.
class ResourceManager {
public:
    ResourceManager(VulkanDevice& device, GpuResources& resources, FrameLoop& frames, PipelineCache& pipelines,
                    VkDescriptorSetLayout materialLayout, VkPipelineLayout sceneLayout, VkFormat hdrFormat,
                    VkFormat depthFormat);
    ~ResourceManager();
    ResourceManager(const ResourceManager&) = delete;
    ResourceManager& operator=(const ResourceManager&) = delete;

    Result<MeshHandle> createMesh(const MeshData& mesh, const std::string& name);
    void destroy(MeshHandle h);
    const GpuMesh* mesh(MeshHandle h) const { return mMeshes.get(h); }

    Result<TextureHandle> createTexture(const Image8& image, bool srgb, const std::string& name);
    Result<TextureHandle> createTexture(const TextureDesc& desc, const void* pixels, size_t bytes);
    Result<BufferHandle> createBuffer(const BufferDesc& desc, const void* data);
    Status updateBuffer(BufferHandle h, const void* data, uint64_t size, uint64_t offset);
    void destroy(BufferHandle h);
    const GpuBuffer* buffer(BufferHandle h) const { return mBuffers.get(h); }
    Result<SamplerHandle> createSampler(const SamplerDescription& desc);
    void destroy(SamplerHandle h);
    void destroy(TextureHandle h);
    const GpuTexture* texture(TextureHandle h) const { return mTextures.get(h); }

    Result<MaterialHandle> createMaterial(const MaterialDesc& desc);
    void destroy(MaterialHandle h);
    const GpuMaterial* material(MaterialHandle h) const { return mMaterials.get(h); }

    size_t liveCount() const {
        return mMeshes.size() + mTextures.size() + mMaterials.size() + mBuffers.size() + mSamplers.size();
    }

private:
    VulkanDevice& mDevice;
    GpuResources& mResources;
    FrameLoop& mFrames;
    PipelineCache& mPipelines;
    VkDescriptorSetLayout mMaterialLayout;
    VkPipelineLayout mSceneLayout;
    VkFormat mHdrFormat;
    VkFormat mDepthFormat;
    VkSampler mSampler = VK_NULL_HANDLE;
    GpuImage mWhite;
    HandlePool<GpuMesh, MeshTag> mMeshes;
    HandlePool<GpuTexture, TextureTag> mTextures;
    HandlePool<GpuMaterial, MaterialTag> mMaterials;
    HandlePool<GpuBuffer, BufferTag> mBuffers;
    HandlePool<VkSampler, SamplerTag> mSamplers;
};

} // namespace penumbra
