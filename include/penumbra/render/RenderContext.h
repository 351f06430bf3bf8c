// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/MeshData.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/LightingProfile.h"
#include "penumbra/render/FloorCase.h"
#include "penumbra/render/Material.h"
#include "penumbra/render/PassCounters.h"
#include "penumbra/render/ResourceTypes.h"
#include "penumbra/render/RenderSettings.h"
#include "penumbra/render/SceneView.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace penumbra {

class Window;
class VulkanDevice;
class MemoryAllocator;
class GpuResources;
class Swapchain;
class FrameLoop;
class ShaderLibrary;
class PipelineCache;
class ResourceManager;
class FrameResources;
class ShadowPass;
class ScenePass;
class SceneTargets;
class GeometryPass;
class LightCullPass;
class DeferredLightingPass;
class AtmospherePass;
class IblPass;
class LightBuffers;
struct Frame;
struct LightPlan;
class FloorProbe;
class PostChain;
class HdrOverridePass;
class ImGuiOverlay;
class InstanceWriter;

struct RenderConfig {
    Window* window = nullptr; // null: headless
    uint32_t width = 1280;    // headless target size
    uint32_t height = 720;
    bool validation = false;
    std::string deviceSubstring;
    bool ui = false; // create the ImGui overlay (the caller owns the ImGui context)
    bool vsync = true;
    std::string shaderCacheDir; // empty: defaultShaderCacheDir()
    std::vector<LightingProfile> lightingProfiles; // for render.pipeline=auto; empty: the built-in default
    // Device lost or out of memory, from start-up on (see RenderContext::setFatalHandler).
    std::function<void(bool deviceLost)> onFatal;
};

// Prepass: the Forward+ depth pre-pass or the deferred G-buffer; LightCull: tile or cluster
// light lists; Lighting: deferred lighting.
// Sky: the atmosphere's LUTs (only in frames that recompute one).
enum class PassId : uint32_t { Shadow = 0, Scene, Post, Overlay, Prepass, LightCull, Lighting, Sky, Count };
const char* passName(PassId pass);

// Linear RGB cube faces, Vulkan's face order (+X, -X, +Y, -Y, +Z, -Z), texel (s, t) of a face at
// faces[f][t * size + s].
struct CubeImage {
    uint32_t size = 0;
    std::array<std::vector<glm::vec3>, 6> faces;
};
// An octahedral map (Cigolle et al. 2014): texel (x, y) at texels[y * size + x] holds direction
// octDecode(((x, y) + 0.5) / size * 2 - 1).
struct OctahedralImage {
    uint32_t size = 0;
    std::vector<glm::vec3> texels;
};
struct IblImages {
    CubeImage environment;
    OctahedralImage irradiance;               // E / pi
    std::vector<OctahedralImage> prefiltered; // mip m: roughness m / (mips - 1)
};

// Draws of one pass in one frame: items (entities) drawn, the draw calls they took (instanced
// draws merge items of one mesh and material) and the items culled before it.
struct PassDraws {
    uint32_t items = 0;
    uint32_t calls = 0;
    uint32_t culled = 0;
};

struct RenderStats {
    std::array<double, static_cast<size_t>(PassId::Count)> gpuMs{}; // negative: pass did not run
    double gpuTotalMs = 0.0;
    uint64_t frames = 0;
    uint64_t deviceMemoryReserved = 0; // bytes in device-memory blocks
    uint64_t deviceMemoryUsed = 0;
    uint64_t drawCalls = 0;
    uint32_t drawsCulled = 0; // of the last frame: scene draws outside the camera's frustum
    uint64_t shadowRenders = 0; // frames whose shadow map was (re)rendered
    // Of the last frame, per pass. Shadow: casters drawn and culled (their shadow cannot reach the
    // view), all zero when the cached map was kept; Scene and Prepass: culled = outside the frustum.
    std::array<PassDraws, static_cast<size_t>(PassId::Count)> passDraws{};
    uint64_t shaderCacheHits = 0;
    uint64_t shaderCompiles = 0;
    // Point and spot lights of the most recent frame.
    LightPipeline lightPipeline = LightPipeline::Forward; // what ran (auto resolved)
    uint32_t lightCount = 0;
    uint32_t lightListCapacity = 0;  // indices per tile or cluster list
    uint32_t lightOverflowCells = 0; // cells over capacity in the last completed frame (they used every light)
    uint32_t lightMaxPerCell = 0;
    double lightsPerPixel = -1.0;    // lights evaluated per pixel in the last counting frame; < 0: none yet
    // Per pass, of the last frame captured with CaptureRequest::passCounters.
    std::array<PassCounters, static_cast<size_t>(PassId::Count)> passCounters{};
};

// RenderContext::exposureReadout().
struct ExposureReadout {
    float ev100 = 0.0f;
    float scale = 0.0f;
    float targetEv100 = 0.0f;
    bool adapted = false;
    uint32_t pixels = 0; // finite pixels binned
    std::vector<uint32_t> histogram;
};

// What renderFrame() should copy back to the CPU (slow: it waits for the frame to finish).
struct CaptureRequest {
    bool display = false; // the tone-mapped image as shown, sRGB
    bool hdr = false;     // the linear HDR scene target
    bool includeUi = false;
    uint32_t vertexPositions = 0; // read back this many positions written by water_capture.vert
    bool countLights = false;     // count lights evaluated per pixel (RenderStats::lightsPerPixel)
    bool passCounters = false;    // pipeline statistics per pass (RenderStats::passCounters)
};

// All Vulkan lives behind this class: device, frames in flight, resources and the fixed pass
// sequence shadow -> scene (+ sky) -> post -> ImGui overlay. Windowed and headless run the same
// passes. Not copyable; one per device; main thread only.
class RenderContext {
public:
    static Result<std::unique_ptr<RenderContext>> create(const RenderConfig& config, Log& log);
    static Result<std::vector<std::string>> listDevices(Log& log);
    ~RenderContext();
    RenderContext(const RenderContext&) = delete;
    RenderContext& operator=(const RenderContext&) = delete;

    // Resources: safe to create and destroy at any point; destruction is deferred until the GPU
    // has finished with the object, while the handle dies at once.
    Result<MeshHandle> createMesh(const MeshData& mesh, const std::string& name);
    void destroy(MeshHandle mesh);
    bool meshBounds(MeshHandle mesh, glm::vec3& outMin, glm::vec3& outMax) const;
    Result<TextureHandle> createTexture(const Image8& image, bool srgb, const std::string& name);
    Result<TextureHandle> loadTexture(const std::string& path, bool srgb);
    void destroy(TextureHandle texture);
    // Any size and format; `pixels` (may be null) holds every face/texel tightly packed.
    Result<TextureHandle> createTexture(const TextureDesc& desc, const void* pixels, size_t bytes);
    Result<MaterialHandle> createMaterial(const MaterialDesc& desc);
    void destroy(MaterialHandle material);
    Result<BufferHandle> createBuffer(const BufferDesc& desc, const void* data = nullptr);
    // Writes [offset, offset+size) of the buffer (host-visible: directly; else through staging).
    Status updateBuffer(BufferHandle buffer, const void* data, uint64_t size, uint64_t offset = 0);
    void destroy(BufferHandle buffer);
    Result<SamplerHandle> createSampler(const SamplerDescription& desc);
    void destroy(SamplerHandle sampler);
    size_t liveResourceCount() const;
    // Pipelines held by the pipeline cache: one per distinct pipeline state asked for so far; a
    // shader reload replaces pipelines, it never adds any.
    size_t pipelineCount() const;

    // Records and submits one frame. Returns false when nothing could be drawn (minimised window).
    bool renderFrame(const SceneView& view, const RenderSettings& settings, const CaptureRequest& capture = {});
    const Image8& capturedDisplay() const { return mCapturedDisplay; }
    const ImageF& capturedHdr() const { return mCapturedHdr; }
    // Shows `image` (linear RGB, the target's size) in place of the scene from the next frame on:
    // it replaces the HDR target after the scene passes, so exposure and tone mapping treat it as
    // the engine's own image. An empty image ends it; a size other than the target's is not shown.
    // Waits for the device.
    void setHdrOverride(const ImageF& image);
    // The image-based lighting as the last frame left it (waits for the device): the sky's
    // environment cube (mip 0), the SH9 irradiance map (E / pi) and each prefiltered mip.
    IblImages captureIbl();
    const std::vector<glm::vec4>& capturedPositions() const { return mCapturedPositions; }
    // Automatic exposure's state after the last frame (waits for the device): the adapted EV100,
    // the multiplier the tone mapper used, the target EV100 of the frame's histogram, whether it
    // has adapted at all, and that histogram (bins over [histogramMinEv, histogramMaxEv]).
    ExposureReadout exposureReadout();
    // The post chain's passes of the last frame, in the order they ran.
    std::vector<std::string> postSchedule() const;

    // Runs one device micro-benchmark (`--bench floor`) in `frames` frames of its own, each
    // waited for: GPU ms of each frame's probe and the pipeline statistics of the last.
    struct FloorTiming {
        std::vector<double> ms;
        PassCounters counters;
    };
    Result<FloorTiming> measureFloor(const FloorCase& c, int frames);

    // Recompiles edited shaders and rebuilds the pipelines that use them.
    void reloadChangedShaders();
    // Headless only: new offscreen target size.
    void resizeHeadless(uint32_t width, uint32_t height);
    // Windowed: the framebuffer size changed.
    void notifyWindowResized();
    void waitIdle();

    // Called when the device is lost or out of memory (a fatal error: the process aborts after
    // it unless the handler ends it). `deviceLost` distinguishes the two.
    using FatalHandler = std::function<void(bool deviceLost)>;
    void setFatalHandler(FatalHandler handler);

    RenderStats stats() const;
    uint64_t validationMessageCount() const;
    std::string deviceName() const;
    uint32_t targetWidth() const;
    uint32_t targetHeight() const;

private:
    RenderContext(const RenderConfig& config, Log& log);
    Status init();
    void captureImages(const CaptureRequest& capture);
    // Records the passes between the shadow map and post processing for the frame's light pipeline.
    // Removes the draws the camera cannot see (none with culling off) and counts them.
    void cullToFrustum(SceneView& view, bool cull);
    void recordScene(const Frame& frame, const LightPlan& plan, const SceneView& view, const RenderSettings& settings,
                     bool shadowsOn, bool countLights, InstanceWriter& instances);

    RenderConfig mConfig;
    Log& mLog;
    std::unique_ptr<VulkanDevice> mDevice;
    std::unique_ptr<MemoryAllocator> mAllocator;
    std::unique_ptr<GpuResources> mResources;
    std::unique_ptr<Swapchain> mSwapchain;
    std::unique_ptr<FrameLoop> mFrames;
    std::unique_ptr<ShaderLibrary> mShaders;
    std::unique_ptr<PipelineCache> mPipelines;
    std::unique_ptr<ResourceManager> mManager;
    std::unique_ptr<FrameResources> mFrameResources;
    std::unique_ptr<ShadowPass> mShadowPass;
    std::unique_ptr<SceneTargets> mTargets;
    std::unique_ptr<ScenePass> mScenePass;
    std::unique_ptr<GeometryPass> mGeometryPass;
    std::unique_ptr<LightCullPass> mLightCull;
    std::unique_ptr<DeferredLightingPass> mDeferred;
    std::unique_ptr<AtmospherePass> mAtmosphere;
    std::unique_ptr<IblPass> mIbl;
    std::unique_ptr<LightBuffers> mLightBuffers;
    LightingProfile mLightingProfile;
    std::unique_ptr<PostChain> mPostChain;
    double mLastFrameTime = -1.0; // SceneView::time of the last frame (auto exposure's time step)
    std::unique_ptr<HdrOverridePass> mHdrOverride;
    std::unique_ptr<FloorProbe> mFloorProbe; // made on first use
    std::unique_ptr<ImGuiOverlay> mOverlay;
    Image8 mCapturedDisplay;
    ImageF mCapturedHdr;
    std::vector<glm::vec4> mCapturedPositions;
    uint64_t mFramesRendered = 0;
    uint64_t mDrawCalls = 0;
    uint32_t mDrawsCulled = 0;
    std::array<PassDraws, static_cast<size_t>(PassId::Count)> mPassDraws{}; // of the last frame
    uint64_t mShadowRenders = 0;
    uint64_t mShadowKey = 0; // what the current shadow map shows; 0 = nothing valid
    uint32_t mCellCapacity = 64;
    RenderStats mLightStats;  // the light fields of stats()
    FatalHandler mFatalHandler;
};

} // namespace penumbra
