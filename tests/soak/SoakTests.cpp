// SPDX-License-Identifier: MIT
// Soak (RELIABILITY.md E7): thousands of frames headless on lavapipe with validation on, switching
// demo scenes, light counts and light pipelines, creating and destroying textured objects, and
// hot-reloading a good and a broken post.frag in turn. Resident memory, live resources and
// device memory must come back to the same values whenever the same state is reached again, and
// the pipeline cache must stop growing once every scene was visited (one pipeline per state).
//
// PENUMBRA_SOAK_FRAMES overrides the frame count (docs/fuzzing.md, "Soak and sanitizers").
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "app/SceneExtraction.h"
#include "app/SettingsBinding.h"
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/hierarchy/Primitives.h"
#include "support/HeadlessFixture.h"
#include "support/ScopedEnv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <unistd.h>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kWidth = 64, kHeight = 36;
// 10,000 frames take about 7 minutes on two cores (docs/fuzzing.md): too long for every run.
constexpr uint32_t kDefaultFrames = 3000;
constexpr uint32_t kWarmupFrames = 1000;
constexpr uint32_t kReloads = 500;
// One visit of a scene walks through every (pipeline, light count) pair once.
constexpr uint32_t kSettingsFrames = 20;
constexpr uint32_t kVisitFrames = 240; // 4 pipelines x 3 counts x kSettingsFrames
constexpr uint32_t kChurnEvery = 4;
constexpr size_t kMaxChurn = 6;
constexpr uint64_t kRssBound = 16ull << 20;

const char* const kScenes[] = {"lights", "default", "water", "terrain", "hierarchy", "models"};
const LightPipeline kPipelines[] = {LightPipeline::Forward, LightPipeline::ForwardPlus, LightPipeline::Deferred,
                                    LightPipeline::Clustered};
const int kLightCounts[] = {0, 64, 512};

uint32_t soakFrames() {
    const char* v = std::getenv("PENUMBRA_SOAK_FRAMES");
    if (!v || !*v) return kDefaultFrames;
    const unsigned long n = std::strtoul(v, nullptr, 10);
    return n > 0 ? uint32_t(std::min<unsigned long>(n, 10'000'000ul)) : kDefaultFrames;
}

// After malloc_trim, so that heap pages glibc keeps for reuse do not count as growth.
uint64_t residentBytes() {
    ::malloc_trim(0);
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * uint64_t(::sysconf(_SC_PAGESIZE));
}

fs::path freshDir(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("penumbra-soak-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::trunc) << text; }

struct Snapshot {
    uint32_t frame = 0;
    double seconds = 0.0; // since the start of the soak
    uint64_t rss = 0;
    size_t liveResources = 0;
    size_t pipelines = 0;
    uint64_t deviceMemoryUsed = 0;
    uint64_t deviceMemoryReserved = 0;
};

std::string describe(const Snapshot& s) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "frame %u (%.0f s): RSS %.1f MiB, %zu live resources, %zu pipelines, device memory %.2f / %.2f MiB",
                  s.frame, s.seconds, double(s.rss) / 1048576.0, s.liveResources, s.pipelines,
                  double(s.deviceMemoryUsed) / 1048576.0, double(s.deviceMemoryReserved) / 1048576.0);
    return text;
}

// A textured object owning its mesh, texture and material.
struct ChurnObject {
    Entity entity;
    MeshHandle mesh;
    TextureHandle texture;
    MaterialHandle material;
};

class Soak : public HeadlessRenderTest {
protected:
    void TearDown() override {
        HeadlessRenderTest::TearDown();
        if (!mShaderRoot.empty()) fs::remove_all(mShaderRoot);
        if (!mCacheDir.empty()) fs::remove_all(mCacheDir);
    }

    void addChurn(uint32_t serial) {
        MeshData data = serial % 2 ? makeCube(0.6f) : makeUvSphere(0.35f, 8 + serial % 9, 6 + serial % 5);
        auto mesh = mRender->createMesh(data, "soak.mesh");
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        Image8 image{.width = 4 + serial % 5, .height = 4, .rgba = {}};
        image.rgba.resize(size_t(image.width) * image.height * 4);
        for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = uint8_t(i * 37 + serial * 11);
        auto texture = mRender->createTexture(image, true, "soak.texture");
        ASSERT_TRUE(texture.ok()) << texture.error().message;
        MaterialDesc desc;
        desc.name = "soak.material";
        desc.baseColor = glm::vec4(0.5f + 0.5f * float(serial % 3) / 2.0f, 0.7f, 0.6f, 1.0f);
        desc.albedoTexture = *texture;
        desc.cull = serial % 5 == 0 ? CullMode::None : CullMode::Back;
        auto material = mRender->createMaterial(desc);
        ASSERT_TRUE(material.ok()) << material.error().message;
        Entity e = mScene.createEntity("soak.object");
        const float a = float(serial) * 0.9f;
        mScene.add(e, Transform{.position = mFocus + glm::vec3(3.0f * std::cos(a), 0.8f, 3.0f * std::sin(a))});
        mScene.add(e, Render{.mesh = *mesh, .material = *material});
        mChurn.push_back({e, *mesh, *texture, *material});
    }

    void removeOldestChurn() {
        const ChurnObject o = mChurn.front();
        mChurn.pop_front();
        mScene.destroyEntity(o.entity);
        mRender->destroy(o.material);
        mRender->destroy(o.texture);
        mRender->destroy(o.mesh);
    }

    // Builds scene `name`, its camera and its parameter settings on top of the soak's base settings.
    bool enterScene(const std::string& name) {
        mSettings = baseSettings();
        auto loaded = buildDemoScene(name, mScene, *mRender, &mSettings.water);
        if (!loaded.ok()) {
            ADD_FAILURE() << name << ": " << loaded.error().message;
            return false;
        }
        mLoaded = std::move(*loaded);
        ParameterRegistry registry;
        CameraSettings camera;
        bindSettings(registry, mSettings, camera);
        for (const auto& [key, value] : mLoaded->settings) {
            Status s = registry.set(key, value);
            EXPECT_TRUE(s.ok()) << name << ": " << key << "=" << value << ": " << (s ? "" : s.error().message);
        }
        CameraController controller;
        controller.setOrbit(mLoaded->focus, mLoaded->distance, mLoaded->yawDeg, mLoaded->pitchDeg);
        controller.apply(*mScene.get<Transform>(mLoaded->camera));
        mFocus = mLoaded->focus;
        return true;
    }

    // Back to the empty state: no scene, no churn objects, every graveyard flushed.
    void leaveScene() {
        while (!mChurn.empty()) removeOldestChurn();
        if (mLoaded) releaseScene(*mLoaded, mScene, *mRender);
        mLoaded.reset();
        mRender->waitIdle();
    }

    Snapshot snapshot(uint32_t frame, double seconds) const {
        const RenderStats stats = mRender->stats();
        return {frame, seconds, residentBytes(), mRender->liveResourceCount(), mRender->pipelineCount(),
                stats.deviceMemoryUsed, stats.deviceMemoryReserved};
    }

    static RenderSettings baseSettings() {
        RenderSettings s;
        s.shadow.resolution = 512; // the soak is about lifetimes, not shadow detail
        s.vsync = false;
        return s;
    }

    fs::path mShaderRoot, mCacheDir;
    RenderSettings mSettings = baseSettings();
    std::optional<LoadedScene> mLoaded;
    std::deque<ChurnObject> mChurn;
    glm::vec3 mFocus{0.0f};
};

TEST_F(Soak, ScenesLightsResourcesAndShaderReloadsStayFlat) {
    const uint32_t frames = soakFrames();
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();

    mShaderRoot = freshDir("shaders");
    const fs::path shaders = mShaderRoot / "shaders";
    fs::copy(PENUMBRA_SHADER_DIR, shaders, fs::copy_options::recursive);
    mCacheDir = freshDir("cache");
    ScopedEnv shaderDir("PENUMBRA_SHADER_DIR", shaders.c_str());

    uint64_t rebuilt = 0, keptErrors = 0, validationAfterDevice = 0;
    bool deviceGone = false;
    mLog.setObserver([&](const LogEntry& e) {
        if (e.message.rfind("rebuilt pipeline ", 0) == 0) ++rebuilt;
        if (e.message.find("(the previous version of post.frag and its pipelines stay in use)") != std::string::npos)
            ++keptErrors;
        if (deviceGone && e.source == "validation" && e.level >= LogLevel::Warning) ++validationAfterDevice;
    });
    // The observer points at this function's locals: unhook it on every way out, before TearDown.
    struct ObserverReset {
        Log& log;
        ~ObserverReset() { log.setObserver({}); }
    } observerReset{mLog};

    RenderConfig config{.width = kWidth, .height = kHeight, .validation = true, .shaderCacheDir = mCacheDir.string()};
    auto render = RenderContext::create(config, mLog);
    ASSERT_TRUE(render.ok()) << render.error().message;
    mRender = std::move(*render);
    mWidth = kWidth;
    mHeight = kHeight;

    const fs::path post = shaders / "post.frag";
    const std::string goodPost = readFile(post);
    ASSERT_FALSE(goodPost.empty());
    const auto mtimeBase = fs::last_write_time(post);

    const uint32_t reloadEvery = std::max(1u, frames / kReloads);
    // The first empty state after the warm-up and after every scene was visited once.
    const uint32_t cycleFrames = kVisitFrames * uint32_t(std::size(kScenes));
    const uint32_t baselineFrame = std::max((kWarmupFrames + kVisitFrames - 1) / kVisitFrames * kVisitFrames, cycleFrames);
    uint32_t reloads = 0, churnSerial = 0, sceneIndex = 0;
    std::optional<Snapshot> baseline;
    std::vector<Snapshot> snapshots;
    std::vector<size_t> liveAtVisitEnd; // with the scene and its objects still loaded
    Clock::duration reloadTime{}, sceneTime{}, churnTime{};

    for (uint32_t frame = 0; frame < frames; ++frame) {
        if (frame % kVisitFrames == 0) {
            const auto t0 = Clock::now();
            if (frame > 0) {
                liveAtVisitEnd.push_back(mRender->liveResourceCount());
                leaveScene();
                snapshots.push_back(snapshot(frame, std::chrono::duration<double>(Clock::now() - started).count()));
                if (!baseline && frame >= baselineFrame) baseline = snapshots.back();
            }
            const char* name = kScenes[sceneIndex++ % std::size(kScenes)];
            ASSERT_TRUE(enterScene(name));
            sceneTime += Clock::now() - t0;
        }

        const uint32_t step = (frame % kVisitFrames) / kSettingsFrames;
        mSettings.lighting.pipeline = int(kPipelines[step % std::size(kPipelines)]);
        mSettings.lights.count = kLightCounts[(step / std::size(kPipelines)) % std::size(kLightCounts)];

        if (frame % kChurnEvery == 0) {
            const auto t0 = Clock::now();
            if (mChurn.size() >= kMaxChurn) removeOldestChurn();
            addChurn(churnSerial++);
            churnTime += Clock::now() - t0;
        }

        if (frame % reloadEvery == reloadEvery - 1 && reloads < kReloads) {
            const auto t0 = Clock::now();
            const bool good = reloads % 2 == 1;
            const uint64_t rebuiltBefore = rebuilt, keptBefore = keptErrors;
            if (good) writeFile(post, goodPost + "\n// soak edit " + std::to_string(reloads) + "\n");
            else writeFile(post, goodPost + "\nthis is not GLSL " + std::to_string(reloads) + "\n");
            fs::last_write_time(post, mtimeBase + std::chrono::seconds(reloads + 1));
            mRender->reloadChangedShaders();
            if (good) EXPECT_GT(rebuilt, rebuiltBefore) << "reload " << reloads << " rebuilt no pipeline";
            else EXPECT_EQ(keptErrors, keptBefore + 1) << "reload " << reloads << " was not rejected once";
            EXPECT_EQ(keptErrors, (reloads + 2) / 2);
            ++reloads;
            reloadTime += Clock::now() - t0;
        }

        const double time = double(frame) / 60.0;
        if (mLoaded->update) mLoaded->update(mScene, mSettings, time);
        aimSun(mScene, mLoaded->sun, sunDirection(mSettings.sun), mSettings.sun.color, mSettings.sun.intensity);
        mScene.updateTransforms(time, 1.0 / 60.0);
        const SceneView view = extractSceneView(mScene, mLoaded->camera, float(kWidth) / float(kHeight), *mRender, time);
        ASSERT_TRUE(mRender->renderFrame(view, mSettings)) << "frame " << frame;
        ASSERT_EQ(mRender->validationMessageCount(), 0u) << "validation message at frame " << frame;
    }
    leaveScene();
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    snapshots.push_back(snapshot(frames, seconds));

    for (const Snapshot& s : snapshots) std::printf("[soak] %s\n", describe(s).c_str());
    std::string visits;
    for (size_t i = 0; i < std::min(liveAtVisitEnd.size(), std::size(kScenes)); ++i)
        visits += std::string(" ") + kScenes[i] + "=" + std::to_string(liveAtVisitEnd[i]);
    std::printf("[soak] live resources at the end of the first visits:%s\n", visits.c_str());
    const auto secondsOf = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
    std::printf("[soak] %u frames, %u shader reloads (%llu pipelines rebuilt, %llu bad edits kept the old one), "
                "%.1f s: %.1f s reloading, %.1f s switching scenes, %.1f s creating and destroying objects\n",
                frames, reloads, (unsigned long long)rebuilt, (unsigned long long)keptErrors, seconds,
                secondsOf(reloadTime), secondsOf(sceneTime), secondsOf(churnTime));
    EXPECT_EQ(reloads, std::min(kReloads, frames / reloadEvery));

    const Snapshot& last = snapshots.back();
    if (baseline && last.frame > baseline->frame) {
        EXPECT_EQ(last.liveResources, baseline->liveResources) << describe(*baseline) << "\n" << describe(last);
        // Every pipeline state was reached in the first visits; later visits and reloads add none.
        for (const Snapshot& s : snapshots) {
            if (s.frame > baseline->frame) {
                EXPECT_EQ(s.pipelines, baseline->pipelines) << describe(*baseline) << "\n" << describe(s);
            }
        }
        EXPECT_EQ(last.deviceMemoryUsed, baseline->deviceMemoryUsed) << describe(*baseline) << "\n" << describe(last);
        EXPECT_LT(last.rss, baseline->rss + kRssBound) << describe(*baseline) << "\n" << describe(last);
    } else {
        std::printf("[soak] too few frames for a baseline after the %u-frame warm-up: nothing compared\n",
                    kWarmupFrames);
    }
    // Every empty state, warm-up included, holds the same resources, and so does every visit of a
    // scene at its end.
    for (const Snapshot& s : snapshots) EXPECT_EQ(s.liveResources, snapshots.front().liveResources) << describe(s);
    for (size_t i = std::size(kScenes); i < liveAtVisitEnd.size(); ++i)
        EXPECT_EQ(liveAtVisitEnd[i], liveAtVisitEnd[i - std::size(kScenes)])
            << "visit " << i << " of " << kScenes[i % std::size(kScenes)];

    // Object-lifetime validation reports any Vulkan object still alive at vkDestroyDevice.
    mRender->waitIdle();
    EXPECT_EQ(mRender->validationMessageCount(), 0u);
    deviceGone = true;
    mRender.reset();
    EXPECT_EQ(validationAfterDevice, 0u) << "validation messages while the device was destroyed (see the log above)";
}

} // namespace
} // namespace penumbra
