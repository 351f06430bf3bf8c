// SPDX-License-Identifier: MIT
#include "penumbra/render/RenderContext.h"

#include "core/Paths.h"
#include "penumbra/window/Window.h"
#include "render/CameraRelative.h"
#include "render/DrawBatches.h"
#include "render/FloorProbe.h"
#include "render/FrameResources.h"
#include "render/Frustum.h"
#include "render/LightBuffers.h"
#include "render/FrameUniformsBuilder.h"
#include "render/LightPlan.h"
#include "render/SceneTargets.h"
#include "render/ShadowCascades.h"
#include "render/ShadowReach.h"
#include "render/AtmosphereModel.h"
#include "render/passes/AtmospherePass.h"
#include "render/passes/IblPass.h"
#include "render/passes/DeferredLightingPass.h"
#include "render/passes/GeometryPass.h"
#include "render/passes/LightCullPass.h"
#include "render/PipelineCache.h"
#include "render/ResourceManager.h"
#include "render/passes/ImGuiOverlay.h"
#include "render/passes/HdrOverridePass.h"
#include "render/passes/post/AutoExposureEffect.h"
#include "render/passes/post/PostChain.h"
#include "render/passes/ScenePass.h"
#include "render/passes/ShadowPass.h"
#include "render/shader/ShaderLibrary.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/MemoryAllocator.h"
#include "render/vulkan/Readback.h"
#include "render/vulkan/Surface.h"
#include "render/vulkan/Swapchain.h"
#include "render/vulkan/VulkanDevice.h"

#include "interop.h"

#include <algorithm>
#include <cstring>

namespace penumbra {

const char* passName(PassId pass) {
    switch (pass) {
    case PassId::Shadow: return "shadow";
    case PassId::Scene: return "scene";
    case PassId::Post: return "post";
    case PassId::Overlay: return "overlay";
    case PassId::Prepass: return "prepass";
    case PassId::LightCull: return "lightcull";
    case PassId::Lighting: return "lighting";
    case PassId::Sky: return "sky";
    case PassId::Count: break;
    }
    return "?";
}

RenderContext::RenderContext(const RenderConfig& config, Log& log) : mConfig(config), mLog(log) {}

Result<std::unique_ptr<RenderContext>> RenderContext::create(const RenderConfig& config, Log& log) {
    std::unique_ptr<RenderContext> rc(new RenderContext(config, log));
    if (Status s = rc->init(); !s) return s.error();
    return rc;
}

Result<std::vector<std::string>> RenderContext::listDevices(Log& log) {
    auto devices = VulkanDevice::listDevices(log);
    if (!devices) return devices.error();
    std::vector<std::string> out;
    for (const auto& d : *devices)
        out.push_back(d.name + " (" + d.type + ", Vulkan " + std::to_string(VK_API_VERSION_MAJOR(d.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_MINOR(d.apiVersion)) + ", " + d.driver + ")");
    return out;
}

Status RenderContext::init() {
    if (mConfig.onFatal) setFatalHandler(mConfig.onFatal);
    DeviceConfig dc;
    dc.validation = mConfig.validation;
    dc.deviceSubstring = mConfig.deviceSubstring;
    if (mConfig.window) {
        dc.instanceExtensions = surfaceInstanceExtensions();
        Window* window = mConfig.window;
        dc.createSurface = [window](VkInstance instance) { return createWindowSurface(instance, *window); };
    }
    auto device = VulkanDevice::create(dc, mLog);
    if (!device) return device.error();
    mDevice = std::move(*device);
    mAllocator = std::make_unique<MemoryAllocator>(*mDevice);
    mResources = std::make_unique<GpuResources>(*mDevice, *mAllocator);

    VkExtent2D extent{mConfig.width, mConfig.height};
    std::function<VkExtent2D()> framebufferSize;
    if (mConfig.window) {
        Window* window = mConfig.window;
        framebufferSize = [window] { return VkExtent2D{window->framebufferWidth(), window->framebufferHeight()}; };
        extent = framebufferSize();
        mSwapchain = std::make_unique<Swapchain>(*mDevice, extent, mConfig.vsync);
        extent = mSwapchain->extent();
    }
    mFrames = std::make_unique<FrameLoop>(*mDevice, *mResources, mSwapchain.get(), extent, framebufferSize);
    mShaders = std::make_unique<ShaderLibrary>(
        shaderDir(), mConfig.shaderCacheDir.empty() ? defaultShaderCacheDir() : mConfig.shaderCacheDir, mLog);
    // Compile every built-in shader up front: a broken shader tree is a start-up error, not an abort.
    for (const char* name : {"scene.vert", "scene.frag", "gbuffer.frag", "shadow.vert", "fullscreen.vert", "sky.vert",
                             "sky.frag", "post.frag", "exposure_histogram.comp", "exposure_adapt.comp", "light_tiles.comp", "light_clusters.comp", "deferred.comp", "deferred.frag",
                             "atmosphere_transmittance.comp", "atmosphere_multiscatter.comp", "atmosphere_skyview.comp",
                             "atmosphere_aerial.comp", "atmosphere_irradiance.comp", "ibl_environment.comp",
                             "ibl_sh.comp", "ibl_irradiance.comp", "ibl_prefilter.comp"})
        if (auto s = mShaders->get(name); !s) return s.error();
    mPipelines = std::make_unique<PipelineCache>(*mDevice, *mShaders, *mFrames);
    mFrameResources = std::make_unique<FrameResources>(*mDevice, *mResources);
    mManager = std::make_unique<ResourceManager>(*mDevice, *mResources, *mFrames, *mPipelines,
                                                 mFrameResources->materialSetLayout(), mFrameResources->sceneLayout(),
                                                 SceneTargets::kHdrFormat, SceneTargets::kDepthFormat);
    mShadowPass = std::make_unique<ShadowPass>(*mDevice, *mResources, *mPipelines, *mFrameResources,
                                               static_cast<uint32_t>(RenderSettings{}.shadow.resolution));
    mTargets = std::make_unique<SceneTargets>(*mDevice, *mResources, *mFrameResources, extent);
    mScenePass = std::make_unique<ScenePass>(*mPipelines, *mFrameResources);
    mGeometryPass = std::make_unique<GeometryPass>(*mPipelines, *mFrameResources);
    mLightCull = std::make_unique<LightCullPass>(*mPipelines, *mFrameResources);
    mDeferred = std::make_unique<DeferredLightingPass>(*mPipelines, *mFrameResources);
    mLightBuffers = std::make_unique<LightBuffers>(*mDevice, *mResources, *mFrameResources);
    mAtmosphere = std::make_unique<AtmospherePass>(*mDevice, *mResources, *mPipelines, *mFrameResources);
    mIbl = std::make_unique<IblPass>(*mDevice, *mResources, *mPipelines, *mFrameResources);
    mLightingProfile = profileForDevice(mConfig.lightingProfiles, mDevice->info().name);
    mLog.info("render", "light pipeline profile for " + mDevice->info().name + ": '" + mLightingProfile.device +
                            "' from " + mLightingProfile.source);
    mPostChain = std::make_unique<PostChain>(*mDevice, *mResources, *mPipelines);
    mHdrOverride = std::make_unique<HdrOverridePass>(*mResources);
    if (mConfig.ui) mOverlay = std::make_unique<ImGuiOverlay>(*mDevice, *mResources, mFrames->targetFormat());
    return {};
}

void RenderContext::setFatalHandler(FatalHandler handler) {
    mFatalHandler = std::move(handler);
    setVulkanFatalHandler(
        [](void* context, VkResult result) {
            auto* self = static_cast<RenderContext*>(context);
            if (self->mFatalHandler) self->mFatalHandler(result == VK_ERROR_DEVICE_LOST);
        },
        this);
}

RenderContext::~RenderContext() {
    setVulkanFatalHandler(nullptr, nullptr);
    if (!mDevice) return;
    if (mFrames) mFrames->waitIdle();
    // Reverse creation order; every member below needs the device.
    mOverlay.reset();
    mFloorProbe.reset();
    mPostChain.reset();
    mHdrOverride.reset();
    mIbl.reset();
    mAtmosphere.reset();
    mLightBuffers.reset();
    mDeferred.reset();
    mLightCull.reset();
    mGeometryPass.reset();
    mScenePass.reset();
    mTargets.reset();
    mShadowPass.reset();
    mManager.reset();
    mFrameResources.reset();
    mPipelines.reset();
    mShaders.reset();
    mFrames.reset();
    mSwapchain.reset();
    mResources.reset();
    mAllocator.reset();
    mDevice.reset();
}

namespace {

constexpr uint64_t kMaxGridWords = 32u << 20; // 128 MiB of light lists at most

bool iblOn(const RenderSettings& s) { return s.ibl.enabled && s.material.model == int(ShadingModel::Pbr); }

// What the sky looks like (the IBL is rebuilt when it changes): the sun, the painted sky's terms
// and the atmosphere with the camera's altitude. Never 0.
uint64_t skyKey(const gpu::FrameUniforms& u, const gpu::AtmosphereUniforms& a, const RenderSettings& s) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&h](const void* data, size_t size) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    mix(&s.sky.model, sizeof(s.sky.model));
    mix(&u.sunDirection, sizeof(glm::vec4) * 2); // direction, intensity and colour
    mix(&u.skyParams, sizeof(glm::vec4) * 3);    // the painted sky's disc, horizon and sun terms
    mix(&a, sizeof(a));
    return h ? h : 1;
}

// How far from a visible point's own light-space position its shadow lookup may read the map,
// in light-space NDC (x, y over -1..1, z over 0..1): the normal offset plus the filter's reach in
// texels (hard and box PCF: the 2x2 gather around each tap; Poisson: 2 texels; PCSS: its largest
// radius), plus a texel for rounding.
float shadowLookupTexels(const RenderSettings& s) {
    const int filter = std::clamp(s.shadow.pcfRadius, 0, 5);
    const float texels = filter == PENUMBRA_SHADOW_POISSON ? 2.0f
                         : filter == PENUMBRA_SHADOW_PCSS  ? std::max(s.shadow.pcssMaxRadius, s.shadow.pcssMinRadius)
                                                           : float(filter);
    return texels + 2.0f + std::abs(s.shadow.normalOffset);
}

glm::vec3 shadowLookupMargin(const RenderSettings& s, const ShadowPass::LightFit& light, uint32_t resolution) {
    const float texelWorld = light.width / float(resolution);
    const float world = shadowLookupTexels(s) * texelWorld;
    return {2.0f * world / light.extent.x, 2.0f * world / light.extent.y, world / light.depthRange};
}

// The same for a cascade (its tile spans 2 * halfWidth across the light, depthRange along it).
glm::vec3 cascadeLookupMargin(const RenderSettings& s, const ShadowCascade& c) {
    const double world = double(shadowLookupTexels(s)) * c.texelWorld;
    return glm::vec3(glm::dvec3(world / c.halfWidth, world / c.halfWidth, world / c.depthRange));
}

uint32_t nextPowerOfTwo(uint32_t v) {
    uint32_t p = 1;
    while (p < v && p < (1u << 31)) p <<= 1;
    return p;
}

} // namespace

bool RenderContext::renderFrame(const SceneView& view, const RenderSettings& settings, const CaptureRequest& capture) {
    const int cascadeCount = std::clamp(settings.shadow.cascades, 1, kMaxCascades);
    // Per cascade; a 2x2 atlas of cascades stays within 16384 texels a side.
    const uint32_t shadowRes =
        static_cast<uint32_t>(std::clamp(settings.shadow.resolution, 16, cascadeCount > 1 ? 8192 : 16384));
    if (shadowRes != mShadowPass->resolution() || cascadeCount != mShadowPass->cascades()) {
        mFrames->waitIdle();
        mShadowPass->resize(shadowRes, cascadeCount);
        mShadowKey = 0;
    }
    if (capture.passCounters) mFrames->requestCounters();
    std::optional<Frame> frame = mFrames->begin();
    if (!frame) return false;
    const VkExtent2D extent = frame->target.extent;
    if (extent.width != mTargets->extent().width || extent.height != mTargets->extent().height) {
        // The window (or headless size) changed: the HDR targets follow. Waiting idle here is
        // rare and keeps the descriptor sets that point at the targets simple.
        mFrames->waitIdle();
        mTargets->resize(extent);
    }

    // Light lists: what the frame that last used this slot reported; lists that overflowed grow.
    const LightCounterValues counters = mLightBuffers->counters(frame->index);
    mLightStats.lightOverflowCells = counters.overflowCells;
    mLightStats.lightMaxPerCell = counters.maxCellCount;
    const LightPlan plan = planLights(LightPipeline(std::clamp(settings.lighting.pipeline, 0, 4)),
                                      uint32_t(view.lights.size()), mLightingProfile, extent.width, extent.height);
    if (plan.cells > 0) {
        const uint32_t limit = uint32_t(std::max<uint64_t>(1, kMaxGridWords / plan.cells - 1));
        if (counters.overflowCells > 0 && mCellCapacity < limit)
            mCellCapacity = std::min(nextPowerOfTwo(counters.maxCellCount), limit);
        mCellCapacity = std::min(mCellCapacity, limit);
        if (mLightBuffers->gridTooSmall(plan.cells, mCellCapacity)) {
            mFrames->waitIdle(); // every frame set points at the grid
            mLightBuffers->resizeGrid(plan.cells, mCellCapacity);
        }
    }
    if (plan.pipeline == LightPipeline::Deferred && !mTargets->hasGBuffer()) {
        mFrames->waitIdle();
        mTargets->ensureGBuffer();
    }
    mLightStats.lightPipeline = plan.pipeline;
    mLightStats.lightCount = uint32_t(view.lights.size());
    mLightStats.lightListCapacity = plan.cells > 0 ? mCellCapacity : 0;

    const bool hasCasters = std::any_of(view.draws.begin(), view.draws.end(), [](const DrawItem& d) { return d.castShadows; });
    // A sun that adds no direct light (set dark, or below the horizon) needs no shadow map.
    const bool shadowsOn = settings.shadow.enabled && hasCasters && view.sunIntensity > 0.0f;
    const ShadowPass::LightFit light = ShadowPass::fitLight(view.sunDirection, view.boundsMin, view.boundsMax);
    // Everything below draws the camera-relative view (CameraRelative.h); the shadow map's key
    // stays in world space, so moving the camera does not re-render a static map.
    SceneView drawn = cameraRelative(view);
    ShadowPass::LightFit drawnLight = light;
    drawnLight.viewProj = translatedBy(light.viewProj, view.cameraPosition);
    gpu::FrameUniforms uniforms =
        makeFrameUniforms(drawn, settings, drawnLight, shadowRes, shadowsOn, extent, plan, mCellCapacity);
    uniforms.worldOrigin = glm::vec4(view.cameraPosition, 0.0f);
    // Cascades are fitted in world space (their texel grid is fixed there) and drawn camera-relative.
    CascadeSet cascadeSet;
    if (cascadeCount > 1)
        cascadeSet = fitCascades(light, view, settings.shadow, mShadowPass->resolution(), shadowLookupTexels(settings));
    setCascadeUniforms(uniforms, cascadeSet, settings.shadow, view.cameraPosition, view.nearPlane,
                       mShadowPass->resolution());
    // The physical sky: the sun reaches the ground through the atmosphere's transmittance.
    const bool physicalSky = settings.sky.model == int(SkyModel::Physical);
    const gpu::AtmosphereUniforms atmosphere = makeAtmosphereUniforms(
        settings.atmosphere, view.cameraPosition, view.sunColor * view.sunLightIntensity, settings.sun.angularDiameterDeg);
    if (physicalSky) uniforms.sunColor *= glm::vec4(sunTransmittance(atmosphere, view.sunDirection), 1.0f);
    std::memcpy(mFrameResources->atmosphereUniforms(frame->index), &atmosphere, sizeof(atmosphere));
    if (physicalSky && mAtmosphere->needsRecreate(settings.atmosphere)) {
        mFrames->waitIdle(); // every frame set points at the LUTs
        mAtmosphere->recreate(settings.atmosphere);
    }
    const bool ibl = iblOn(settings);
    if (ibl && mIbl->needsRecreate(settings.ibl)) {
        mFrames->waitIdle(); // every frame set points at the cubes
        mIbl->recreate(settings.ibl);
    }
    std::memcpy(mFrameResources->uniforms(frame->index), &uniforms, sizeof(uniforms));
    const gpu::WaterUniforms water = makeWaterUniforms(settings.water);
    std::memcpy(mFrameResources->waterUniforms(frame->index), &water, sizeof(water));
    VkDescriptorSet frameSet = mFrameResources->frameSet(frame->index);
    VkCommandBuffer cmd = frame->cmd;
    mLightBuffers->record(cmd, frame->index, drawn.lights, drawn.view);

    // Every pass writes its instances' world matrices into this slot's buffer: at most each draw
    // once per pass (shadow, geometry, scene).
    const uint32_t instanceCapacity = mFrameResources->reserveInstances(
        frame->index, uint64_t(2 + cascadeCount) * uint64_t(view.draws.size()) + 1);
    InstanceWriter instances(mFrameResources->instances(frame->index), instanceCapacity);
    mPassDraws = {};
    // The map holds only the casters whose shadow can reach the view (not in the map's own debug
    // view, which shows all of it). Which ones joins the cache key, so the cached map is kept
    // while that set stays the same.
    std::vector<CasterSelection> casters(static_cast<size_t>(cascadeCount));
    if (shadowsOn) {
        const bool cullCasters = settings.shadow.casterCulling && settings.debugView != int(DebugView::ShadowMap);
        std::optional<ShadowReach> reach;
        // Receivers lie inside the scene's bounds unless a vertex shader moves them (water.vert).
        const bool bounded = std::all_of(drawn.draws.begin(), drawn.draws.end(), [&](const DrawItem& d) {
            const GpuMaterial* m = mManager->material(d.material);
            return !m || m->desc.vertexShader == "scene.vert";
        });
        // Grown a little for the rounding between these bounds and the vertices drawn.
        const glm::vec3 slack(1e-4f + 1e-4f * glm::length(drawn.boundsMax - drawn.boundsMin));
        const glm::vec3 receiversMin = drawn.boundsMin - slack, receiversMax = drawn.boundsMax + slack;
        for (int i = 0; i < cascadeCount; ++i) {
            if (cullCasters) {
                const bool one = cascadeCount == 1;
                // A cascade shades only the receivers of its slice of the view: the frustum cut to it.
                glm::mat4 proj = drawn.proj;
                if (!one) {
                    const ShadowCascade& c = cascadeSet.cascades[size_t(i)];
                    const float n = std::max(c.sliceNear, 1e-4f), f = std::max(c.sliceFar, n * 1.0001f);
                    proj[2][2] = f / (n - f);
                    proj[3][2] = -(f * n) / (f - n);
                }
                reach.emplace(proj * drawn.view, one ? drawnLight.viewProj : uniforms.cascadeViewProj[i],
                              one ? shadowLookupMargin(settings, light, shadowRes)
                                  : cascadeLookupMargin(settings, cascadeSet.cascades[size_t(i)]),
                              settings.shadow.pcfRadius != PENUMBRA_SHADOW_PCSS, bounded ? &receiversMin : nullptr,
                              bounded ? &receiversMax : nullptr);
            }
            casters[size_t(i)] = selectCasters(drawn, *mManager, reach ? &*reach : nullptr);
        }
    }
    uint64_t key = shadowsOn ? shadowMapKey(view, light.viewProj, shadowRes) : 0;
    uint32_t culled = 0;
    std::vector<std::vector<const DrawItem*>> casterLists(static_cast<size_t>(cascadeCount));
    for (int i = 0; i < cascadeCount; ++i) {
        const CasterSelection& c = casters[size_t(i)];
        if (c.setKey) key = (key ^ c.setKey) * 1099511628211ull + 1;
        if (cascadeCount > 1) { // the cascades follow the camera: their matrices join the key
            const glm::mat4 m(cascadeSet.cascades[size_t(i)].viewProj);
            const auto* b = reinterpret_cast<const unsigned char*>(&m);
            for (size_t k = 0; k < sizeof(m); ++k) key = (key ^ b[k]) * 1099511628211ull;
            key = (key ^ uint64_t(i + 1)) * 1099511628211ull + 1;
        }
        culled += c.culled;
        casterLists[size_t(i)] = c.casters;
    }
    if (shadowsOn && !(settings.shadow.cacheStatic && key == mShadowKey)) {
        mShadowKey = key;
        mShadowRenders++;
        DrawSubmission submission{instances, settings.instancing, mPassDraws[size_t(PassId::Shadow)], mDrawCalls};
        mFrames->beginPass(*frame, uint32_t(PassId::Shadow));
        mShadowPass->record(cmd, casterLists, *mManager, frameSet, submission);
        mFrames->endPass(*frame, uint32_t(PassId::Shadow));
        mPassDraws[size_t(PassId::Shadow)].culled = culled;
    }
    if (physicalSky || ibl) {
        mFrames->beginPass(*frame, uint32_t(PassId::Sky));
        if (physicalSky)
            mAtmosphere->record(cmd, frameSet, settings.atmosphere, atmosphere, uniforms.invViewProj, view.sunDirection);
        if (ibl) mIbl->record(cmd, frameSet, settings.ibl, skyKey(uniforms, atmosphere, settings), physicalSky);
        mFrames->endPass(*frame, uint32_t(PassId::Sky));
    }
    // The camera's passes draw what it can see.
    cullToFrustum(drawn, settings.frustumCulling);
    recordScene(*frame, plan, drawn, settings, shadowsOn, capture.countLights, instances);
    LightBuffers::recordHostRead(cmd);
    mHdrOverride->record(cmd, mTargets->hdr());
    // Auto exposure adapts over the scene's time; a frame at the same (or an earlier) time, or
    // the first, counts as 1/60 s.
    const double dt = view.time - mLastFrameTime;
    mLastFrameTime = view.time;
    mFrames->beginPass(*frame, uint32_t(PassId::Post));
    mPostChain->record(cmd, frame->index, mTargets->hdr(), frame->target, settings,
                       dt > 0.0 && dt < 1.0 ? float(dt) : 1.0f / 60.0f, mFrames->graveyard());
    mFrames->endPass(*frame, uint32_t(PassId::Post));

    Readback readback(*mResources);
    if (capture.display && !capture.includeUi) readback.recordDisplay(cmd, frame->target);
    if (mOverlay) {
        mFrames->beginPass(*frame, uint32_t(PassId::Overlay));
        mOverlay->record(cmd, frame->target);
        mFrames->endPass(*frame, uint32_t(PassId::Overlay));
    }
    if (capture.display && capture.includeUi) readback.recordDisplay(cmd, frame->target);
    if (capture.hdr) readback.recordHdr(cmd, mTargets->hdr());
    if (mSwapchain)
        transitionImage(cmd, frame->target.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
    const bool wait = readback.pending() || capture.vertexPositions > 0 || capture.countLights || capture.passCounters;
    mFrames->end(*frame, wait);
    if (capture.vertexPositions) mCapturedPositions = mFrameResources->capturedPositions(capture.vertexPositions);
    if (capture.display) mCapturedDisplay = readback.display();
    if (capture.hdr) mCapturedHdr = readback.hdr();
    if (capture.countLights) {
        const LightCounterValues done = mLightBuffers->counters(frame->index);
        mLightStats.lightsPerPixel = double(done.evaluated) / double(uint64_t(extent.width) * extent.height);
        mLightStats.lightOverflowCells = done.overflowCells;
        mLightStats.lightMaxPerCell = done.maxCellCount;
    }
    mFramesRendered++;
    return true;
}

void RenderContext::setHdrOverride(const ImageF& image) {
    mFrames->waitIdle(); // a frame in flight may be copying the staged image
    mHdrOverride->set(image);
}

ExposureReadout RenderContext::exposureReadout() {
    mFrames->waitIdle();
    const ExposureStateData& state = mPostChain->autoExposure().state();
    ExposureReadout out;
    out.ev100 = state.values.x;
    out.scale = state.values.y;
    out.targetEv100 = state.values.z;
    out.adapted = state.values.w != 0.0f;
    out.pixels = state.counts.x;
    out.histogram.assign(std::begin(state.lastBins), std::end(state.lastBins));
    return out;
}

std::vector<std::string> RenderContext::postSchedule() const { return mPostChain->schedule(); }

IblImages RenderContext::captureIbl() {
    mFrames->waitIdle();
    return mIbl->readback();
}

void RenderContext::cullToFrustum(SceneView& view, bool cull) {
    mDrawsCulled = 0;
    if (!cull) return;
    const Frustum frustum(view.proj * view.view);
    std::erase_if(view.draws, [&](const DrawItem& d) {
        const GpuMesh* mesh = mManager->mesh(d.mesh);
        const GpuMaterial* material = mManager->material(d.material);
        // Only scene.vert is known to leave vertices where the mesh's bounds put them (water.vert
        // displaces them); anything else is drawn.
        if (!mesh || !material || material->desc.vertexShader != "scene.vert") return false;
        glm::vec3 lo, hi;
        transformBounds(d.world, mesh->boundsMin, mesh->boundsMax, lo, hi);
        const bool outside = !frustum.intersects(lo, hi);
        mDrawsCulled += outside ? 1u : 0u;
        return outside;
    });
}

Result<RenderContext::FloorTiming> RenderContext::measureFloor(const FloorCase& c, int frames) {
    if (!mFloorProbe) mFloorProbe = std::make_unique<FloorProbe>(*mDevice, *mResources, *mPipelines);
    if (Status s = mFloorProbe->prepare(c); !s) return s.error();
    FloorTiming timing;
    for (int i = 0; i < frames; ++i) {
        if (i + 1 == frames) mFrames->requestCounters();
        std::optional<Frame> frame = mFrames->begin();
        if (!frame) return Error{"floor: no frame to record into"};
        mFrames->beginPass(*frame, uint32_t(PassId::Scene));
        mFloorProbe->record(frame->cmd, c);
        mFrames->endPass(*frame, uint32_t(PassId::Scene));
        mFrames->end(*frame, true);
        timing.ms.push_back(mFrames->passMs()[size_t(PassId::Scene)]);
    }
    timing.counters = mFrames->passCounters()[size_t(PassId::Scene)];
    return timing;
}

void RenderContext::recordScene(const Frame& frame, const LightPlan& plan, const SceneView& view,
                                const RenderSettings& settings, bool shadowsOn, bool countLights,
                                InstanceWriter& instances) {
    VkCommandBuffer cmd = frame.cmd;
    VkDescriptorSet frameSet = mFrameResources->frameSet(frame.index);
    SceneConstants base{.debugView = uint32_t(std::clamp(settings.debugView, 0, int(DebugView::Ibl))),
                        .pcfRadius = uint32_t(std::clamp(settings.shadow.pcfRadius, 0, 5)),
                        .shadows = shadowsOn ? 1u : 0u,
                        .countLights = countLights ? 1u : 0u,
                        .sunLit = view.sunIntensity > 0.0f ? 1u : 0u,
                        .materialModel = uint32_t(std::clamp(settings.material.model, 0, 1)),
                        .energyCompensation = settings.material.energyCompensation ? 1u : 0u,
                        .physicalSky = settings.sky.model == int(SkyModel::Physical) ? 1u : 0u,
                        .ibl = iblOn(settings) ? 1u : 0u,
                        .cascades = uint32_t(mShadowPass->cascades())};
    base.aerialPerspective = base.physicalSky && aerialPerspectiveNeeded(settings.atmosphere, glm::vec3(0.0f),
                                                                           view.boundsMin, view.boundsMax)
                                 ? 1u
                                 : 0u;
    if (base.pcfRadius == PENUMBRA_SHADOW_PCSS) { // other filters keep one pipeline whatever these are
        base.pcssBlockerSamples = uint32_t(std::clamp(settings.shadow.pcssBlockerSamples, 1, 64));
        base.pcssFilterSamples = uint32_t(std::clamp(settings.shadow.pcssFilterSamples, 1, 64));
    }
    ScenePassInput input;
    input.opaque = base;
    input.opaque.lightMode = plan.opaqueMode;
    input.other = base;
    input.other.lightMode = plan.blendedMode;
    DrawSubmission prepass{instances, settings.instancing, mPassDraws[size_t(PassId::Prepass)], mDrawCalls};
    DrawSubmission scene{instances, settings.instancing, mPassDraws[size_t(PassId::Scene)], mDrawCalls};
    mPassDraws[size_t(PassId::Scene)].culled = mDrawsCulled;
    auto timed = [&](PassId pass, auto&& record) {
        mFrames->beginPass(frame, uint32_t(pass));
        record();
        mFrames->endPass(frame, uint32_t(pass));
    };
    if (plan.pipeline == LightPipeline::ForwardPlus || plan.pipeline == LightPipeline::Deferred)
        mPassDraws[size_t(PassId::Prepass)].culled = mDrawsCulled;
    switch (plan.pipeline) {
    case LightPipeline::ForwardPlus:
        timed(PassId::Prepass, [&] {
            mGeometryPass->record(cmd, MaterialPass::DepthOnly, base, view, *mTargets, *mManager, frameSet, prepass);
        });
        timed(PassId::LightCull, [&] { mLightCull->recordTiles(cmd, frameSet, *mTargets, plan.cellsX, plan.cellsY); });
        input.depthWritten = true;
        input.opaque.depthPrepassed = true;
        break;
    case LightPipeline::Clustered:
        timed(PassId::LightCull, [&] { mLightCull->recordClusters(cmd, frameSet, *mTargets); });
        break;
    case LightPipeline::Deferred: {
        timed(PassId::Prepass, [&] {
            mGeometryPass->record(cmd, MaterialPass::GBuffer, base, view, *mTargets, *mManager, frameSet, prepass);
        });
        if (plan.deferredMode == PENUMBRA_LIGHTS_TILES)
            timed(PassId::LightCull, [&] { mLightCull->recordTiles(cmd, frameSet, *mTargets, plan.cellsX, plan.cellsY); });
        SceneConstants lighting = base;
        lighting.lightMode = plan.deferredMode;
        bool lit = false;
        timed(PassId::Lighting, [&] {
            lit = mDeferred->record(cmd, lighting, settings.lighting.deferredShading == 1, frameSet, *mTargets);
        });
        input.depthWritten = true;
        input.colorWritten = lit;
        input.skipDeferrable = lit;
        input.opaque.depthPrepassed = true; // if lighting failed, shade the G-buffer's geometry forward
        break;
    }
    default: break;
    }
    timed(PassId::Scene, [&] {
        mScenePass->record(cmd, view, settings, input, *mTargets, *mManager, frameSet, scene);
    });
}

} // namespace penumbra
