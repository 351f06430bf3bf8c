// SPDX-License-Identifier: MIT
// RenderContext's resource, shader-reload, target and statistics API: thin calls into its parts.
// The frame itself (init, renderFrame and the passes) is RenderContext.cpp.
#include "penumbra/render/RenderContext.h"

#include "penumbra/core/Image.h"
#include "render/PipelineCache.h"
#include "render/ResourceManager.h"
#include "render/shader/ShaderLibrary.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/MemoryAllocator.h"
#include "render/vulkan/Swapchain.h"
#include "render/vulkan/VulkanDevice.h"

namespace penumbra {

Result<MeshHandle> RenderContext::createMesh(const MeshData& mesh, const std::string& name) {
    return mManager->createMesh(mesh, name);
}
void RenderContext::destroy(MeshHandle mesh) { mManager->destroy(mesh); }
bool RenderContext::meshBounds(MeshHandle mesh, glm::vec3& outMin, glm::vec3& outMax) const {
    const GpuMesh* m = mManager->mesh(mesh);
    if (!m) return false;
    outMin = m->boundsMin;
    outMax = m->boundsMax;
    return true;
}
Result<TextureHandle> RenderContext::createTexture(const Image8& image, bool srgb, const std::string& name) {
    return mManager->createTexture(image, srgb, name);
}
Result<TextureHandle> RenderContext::loadTexture(const std::string& path, bool srgb) {
    auto image = readImage8(path);
    if (!image) return image.error();
    return mManager->createTexture(*image, srgb, path);
}
void RenderContext::destroy(TextureHandle texture) { mManager->destroy(texture); }
Result<TextureHandle> RenderContext::createTexture(const TextureDesc& desc, const void* pixels, size_t bytes) {
    return mManager->createTexture(desc, pixels, bytes);
}
Result<MaterialHandle> RenderContext::createMaterial(const MaterialDesc& desc) { return mManager->createMaterial(desc); }
Result<BufferHandle> RenderContext::createBuffer(const BufferDesc& desc, const void* data) {
    return mManager->createBuffer(desc, data);
}
Status RenderContext::updateBuffer(BufferHandle buffer, const void* data, uint64_t size, uint64_t offset) {
    return mManager->updateBuffer(buffer, data, size, offset);
}
void RenderContext::destroy(BufferHandle buffer) { mManager->destroy(buffer); }
Result<SamplerHandle> RenderContext::createSampler(const SamplerDescription& desc) { return mManager->createSampler(desc); }
void RenderContext::destroy(SamplerHandle sampler) { mManager->destroy(sampler); }
void RenderContext::destroy(MaterialHandle material) { mManager->destroy(material); }
size_t RenderContext::liveResourceCount() const { return mManager->liveCount(); }
size_t RenderContext::pipelineCount() const { return mPipelines->size(); }

void RenderContext::reloadChangedShaders() {
    if (!mShaders->anyChanged()) return;
    // The compiler runs in a forked child (CompilerProcess). A fork while lavapipe's threads are
    // rendering can hand the child an allocator lock that nobody releases (seen under ASan: the
    // child hangs until its timeout and the reload is lost); an idle GPU has no such threads busy.
    mFrames->waitIdle();
    auto changed = mShaders->pollChanges();
    if (!changed.empty()) mPipelines->reload(changed);
}

void RenderContext::resizeHeadless(uint32_t width, uint32_t height) {
    if (mSwapchain) return;
    mFrames->resizeHeadless({width, height});
}

void RenderContext::notifyWindowResized() { mFrames->invalidateSwapchain(); }
void RenderContext::waitIdle() { mFrames->waitIdle(); }
uint64_t RenderContext::validationMessageCount() const { return mDevice->validationMessageCount(); }
std::string RenderContext::deviceName() const { return mDevice->info().name; }
uint32_t RenderContext::targetWidth() const { return mFrames->targetExtent().width; }
uint32_t RenderContext::targetHeight() const { return mFrames->targetExtent().height; }

RenderStats RenderContext::stats() const {
    RenderStats s;
    const auto& ms = mFrames->passMs();
    for (size_t i = 0; i < s.gpuMs.size(); ++i) {
        s.gpuMs[i] = ms[i];
        if (ms[i] > 0) s.gpuTotalMs += ms[i];
    }
    s.frames = mFramesRendered;
    const MemoryStats mem = mAllocator->stats();
    s.deviceMemoryReserved = mem.reservedBytes;
    s.deviceMemoryUsed = mem.usedBytes;
    s.drawCalls = mDrawCalls;
    s.drawsCulled = mDrawsCulled;
    s.shadowRenders = mShadowRenders;
    s.passDraws = mPassDraws;
    s.shaderCacheHits = mShaders->cacheHits();
    s.shaderCompiles = mShaders->compiles();
    s.lightPipeline = mLightStats.lightPipeline;
    s.lightCount = mLightStats.lightCount;
    s.lightListCapacity = mLightStats.lightListCapacity;
    s.lightOverflowCells = mLightStats.lightOverflowCells;
    s.lightMaxPerCell = mLightStats.lightMaxPerCell;
    s.lightsPerPixel = mLightStats.lightsPerPixel;
    for (size_t i = 0; i < s.passCounters.size(); ++i) s.passCounters[i] = mFrames->passCounters()[i];
    return s;
}

} // namespace penumbra
