// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/HandlePool.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/MeshData.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/Material.h"
#include "penumbra/render/ResourceTypes.h"
#include "render/PipelineCache.h"
#include "render/vulkan/GpuResources.h"

#include <array>
#include <vector>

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

// The G-buffer (gbuffer.glsl): albedo and specular strength; and the normal, view depth,
// shininess and emission as raw 32-bit words. Normals at 32 bits: at 16 a high Blinn-Phong
// exponent turns the quantisation into visible highlight differences from forward shading. The
// view depth is stored (positions are its pixel's ray times it) rather than taken from the D32
// depth buffer, which is ~1 mm off at 30 m: enough to change the light from a point light
// centimetres from a surface. Two targets, not three: on lavapipe every fetched texture and
// written target costs milliseconds at 1280x720.
inline constexpr VkFormat kGBufferFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kGBufferSurfaceFormat = VK_FORMAT_R32G32B32A32_UINT;
inline constexpr int kGBufferTargets = 2;

// Which variant of a material a scene-pass step draws with.
enum class MaterialPass : uint32_t {
    Color,     // shaded into the HDR target
    DepthOnly, // the Forward+ depth pre-pass (no fragment shader)
    GBuffer,   // the deferred G-buffer (gbuffer.frag, two RGBA16F targets)
};

// Frame-level specialization constants of scene-pass shaders (constant_id 0..2, 4..14); constant 3
// is the material's maps. Compiling them in removes per-pixel branches, which
// software rasterizers such as lavapipe execute on both sides.
struct SceneConstants {
    uint32_t debugView = 0;
    uint32_t pcfRadius = 1;
    uint32_t shadows = 1;
    uint32_t lightMode = 0;   // PENUMBRA_LIGHTS_*
    uint32_t countLights = 0; // add up the lights evaluated per pixel
    uint32_t sunLit = 1;      // 0: the sun adds no direct light (dark or below the horizon), compiled out
    uint32_t materialModel = 0;      // PENUMBRA_MODEL_* (constant 7)
    uint32_t energyCompensation = 1; // constant 8
    uint32_t physicalSky = 0;        // constant 9: reflections of the LUT sky
    uint32_t aerialPerspective = 0;  // constant 10
    uint32_t pcssBlockerSamples = 8; // constants 11 and 12 (lighting.glsl)
    uint32_t pcssFilterSamples = 16;
    uint32_t ibl = 0; // constant 13: the sky's image-based light instead of the constant ambient
    uint32_t cascades = 1; // constant 14: sun shadow cascades (1: one map, per-vertex lookup)
    MaterialPass pass = MaterialPass::Color;
    bool depthPrepassed = false; // depth already laid down: test LESS_OR_EQUAL, do not write
    bool operator==(const SceneConstants&) const = default;
};

// The specialization constants 0..14 of the scene shaders for these constants and material maps.
std::vector<uint32_t> sceneSpecialization(const SceneConstants& c, uint32_t maps);

// Set 1 of the scene shaders: a material's textures (material.glsl), white where it has none.
inline constexpr uint32_t kMaterialTextureSlots = 5;
std::vector<BindingDesc> materialBindings();
// The PENUMBRA_MAP_* bits of a material (its specialization constant 3).
uint32_t materialMaps(const MaterialDesc& d);

struct GpuMaterial {
    MaterialDesc desc;
    PipelineKey key; // without specialization
    bool deferrable = false; // shaded by scene.frag, so it has depth-only and G-buffer variants
    std::vector<std::pair<SceneConstants, uint32_t>> variants;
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
    // False when a texture the material samples was destroyed since: drawing it would read a dead image.
    bool texturesAlive(const MaterialDesc& desc) const;
    // The material's pipeline for these constants, built on first use (a failure keeps drawing
    // nothing for it and is logged once).
    Result<uint32_t> pipelineFor(MaterialHandle h, const SceneConstants& constants);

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
