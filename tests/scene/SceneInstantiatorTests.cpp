// SPDX-License-Identifier: MIT
// Scene files turned into entities and GPU resources (headless lavapipe, validation on), checked
// against the built-in C++ scenes they reproduce.
#include "app/CameraController.h"
#include "app/DemoScenes.h"
#include "scene/PrimitiveMesh.h"
#include "scene/SceneComponents.h"
#include "scene/SceneFile.h"
#include "bench/SceneReference.h"
#include "scene/SceneInstantiator.h"
#include "scene/SceneTestSupport.h"
#include "support/HeadlessFixture.h"
#include "support/ImageCompare.h"

#include <cmath>

namespace penumbra {
namespace {

const std::string kAssimpModels = "/usr/share/assimp/models/glTF2/";

std::string sceneFile(const std::string& name) { return std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/" + name + ".json"; }

// What one entity of a built scene looks like, for comparing two builds.
struct EntitySnapshot {
    std::string name;
    int parent = -1;
    Transform transform;
    bool hasRender = false, castShadows = false, hasCamera = false, hasLight = false;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

std::vector<EntitySnapshot> snapshot(const LoadedScene& s, HierarchyContext& scene, RenderContext& render) {
    std::vector<EntitySnapshot> out;
    for (Entity e : s.entities) {
        EntitySnapshot snap{.name = std::string(scene.name(e))};
        for (size_t i = 0; i < s.entities.size(); ++i)
            if (scene.parent(e) == s.entities[i]) snap.parent = int(i);
        if (const Transform* t = scene.get<Transform>(e)) snap.transform = *t;
        if (const Render* r = scene.get<Render>(e)) {
            snap.hasRender = true;
            snap.castShadows = r->castShadows;
            EXPECT_TRUE(render.meshBounds(r->mesh, snap.boundsMin, snap.boundsMax));
        }
        snap.hasCamera = scene.has<Camera>(e);
        snap.hasLight = scene.has<Light>(e);
        out.push_back(snap);
    }
    return out;
}

class SceneInstantiation : public HeadlessRenderTest {
protected:
    Image8 render(const LoadedScene& loaded) {
        RenderSettings settings;
        CameraController camera;
        camera.setOrbit(loaded.focus, loaded.distance, loaded.yawDeg, loaded.pitchDeg);
        camera.apply(*mScene.get<Transform>(loaded.camera));
        aimSun(mScene, loaded.sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
        renderOnce(loaded.camera, settings, {.display = true});
        return mRender->capturedDisplay();
    }

    // Builds the built-in scene and the file, compares them, and returns how alike their images are.
    CompareResult compareWithBuiltIn(const std::string& name) {
        auto builtIn = buildDemoScene(name, mScene, *mRender);
        EXPECT_TRUE(builtIn.ok());
        if (!builtIn.ok()) return {};
        const auto expected = snapshot(*builtIn, mScene, *mRender);
        const Image8 expectedImage = render(*builtIn);
        const size_t builtInMeshes = builtIn->meshes.size(), builtInMaterials = builtIn->materials.size();
        const LoadedScene builtInCopy = *builtIn;
        releaseScene(*builtIn, mScene, *mRender);

        auto description = loadSceneFile(sceneFile(name));
        EXPECT_TRUE(description.ok()) << (description.ok() ? "" : description.error().message);
        if (!description.ok()) return {};
        std::vector<TextureHandle> textures;
        auto loaded = instantiateScene(*description, std::string(PENUMBRA_RESOURCE_DIR) + "/scenes", mScene,
                                       *mRender, mLog, textures);
        EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
        if (!loaded.ok()) return {};
        EXPECT_TRUE(textures.empty());
        EXPECT_EQ(loaded->name, name);
        EXPECT_EQ(loaded->meshes.size(), builtInMeshes);
        EXPECT_EQ(loaded->materials.size(), builtInMaterials);
        EXPECT_EQ(loaded->focus, builtInCopy.focus);
        EXPECT_EQ(loaded->distance, builtInCopy.distance);
        EXPECT_EQ(loaded->yawDeg, builtInCopy.yawDeg);
        EXPECT_EQ(loaded->pitchDeg, builtInCopy.pitchDeg);
        const auto actual = snapshot(*loaded, mScene, *mRender);
        EXPECT_EQ(actual.size(), expected.size());
        for (size_t i = 0; i < std::min(actual.size(), expected.size()); ++i) {
            const EntitySnapshot &a = actual[i], &b = expected[i];
            EXPECT_EQ(a.name, b.name) << "entity " << i;
            EXPECT_EQ(a.parent, b.parent) << b.name;
            EXPECT_EQ(a.transform.position, b.transform.position) << b.name;
            EXPECT_EQ(a.transform.rotation, b.transform.rotation) << b.name;
            EXPECT_EQ(a.transform.scale, b.transform.scale) << b.name;
            EXPECT_EQ(a.hasRender, b.hasRender) << b.name;
            EXPECT_EQ(a.castShadows, b.castShadows) << b.name;
            EXPECT_EQ(a.hasCamera, b.hasCamera) << b.name;
            EXPECT_EQ(a.hasLight, b.hasLight) << b.name;
            EXPECT_LE(glm::length(a.boundsMin - b.boundsMin), 1e-5f) << b.name;
            EXPECT_LE(glm::length(a.boundsMax - b.boundsMax), 1e-5f) << b.name;
        }
        const Image8 actualImage = render(*loaded);
        releaseScene(*loaded, mScene, *mRender);
        return compareImages(actualImage, expectedImage, 0);
    }
};

TEST_F(SceneInstantiation, DefaultFileBuildsTheBuiltInDefaultScene) {
    createRender(96, 64);
    const size_t resources = mRender->liveResourceCount();
    const CompareResult r = compareWithBuiltIn("default");
    EXPECT_EQ(r.pixelsOver, 0u) << "max diff " << r.maxChannelDiff;
    EXPECT_FALSE(r.sizeMismatch);
    EXPECT_EQ(mScene.entityCount(), 0u);
    EXPECT_EQ(mRender->liveResourceCount(), resources);
}

TEST_F(SceneInstantiation, TerrainFileBuildsTheBuiltInTerrainScene) {
    createRender(96, 64);
    const CompareResult r = compareWithBuiltIn("terrain");
    EXPECT_FALSE(r.sizeMismatch);
    // The height function sums the same waves in a slightly different order: rounding only.
    EXPECT_LE(r.maxChannelDiff, 2);
}

TEST(SceneTerrain, HeightFunctionMatchesTheBuiltInOne) {
    auto d = loadSceneFile(sceneFile("terrain"));
    ASSERT_TRUE(d.ok()) << d.error().message;
    ASSERT_TRUE(d->entities.at(0).primitive.has_value());
    const PrimitiveDescription& p = *d->entities[0].primitive;
    for (float u = 0.0f; u <= 1.0f; u += 1.0f / 128.0f)
        for (float v = 0.0f; v <= 1.0f; v += 1.0f / 128.0f) {
            const float expected = 1.2f * std::sin(u * 9.0f) * std::cos(v * 7.0f) + 0.6f * std::sin((u + v) * 17.0f);
            ASSERT_NEAR(primitiveHeight(p, u, v), expected, 1e-5f) << u << ", " << v;
        }
}

SceneDescription texturedScene(const std::string& secondTexture) {
    SceneDescription d;
    d.name = "textured";
    d.materials = {MaterialDescription{.name = "a", .albedoTexture = "checker.png"},
                   MaterialDescription{.name = "b", .albedoTexture = "checker.png"},
                   MaterialDescription{.name = "c", .albedoTexture = secondTexture}};
    for (int m = 0; m < 3; ++m) {
        EntityDescription e{.name = "object " + std::to_string(m), .material = m};
        e.primitive = PrimitiveDescription{.kind = PrimitiveKind::Cube};
        d.entities.push_back(e);
    }
    return d;
}

// The path tracer reads the same texels the GPU got: every material keeps its decoded albedo
// texture (one image per file), and the reference scene samples it.
TEST_F(SceneInstantiation, TexturedMaterialsKeepTheirTexelsForTheReferences) {
    createRender(64, 64);
    TempDir dir;
    Image8 checker{.width = 2, .height = 2, .rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255}};
    ASSERT_TRUE(writePng(dir.path() + "/checker.png", checker).ok());
    ASSERT_TRUE(writePng(dir.path() + "/second.png", Image8{.width = 1, .height = 1, .rgba = {10, 20, 30, 255}}).ok());
    std::vector<TextureHandle> textures;
    auto loaded = instantiateScene(texturedScene("second.png"), dir.path(), mScene, *mRender, mLog, textures);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    std::vector<std::shared_ptr<const Image8>> images;
    for (Entity e : loaded->entities)
        if (const SceneMaterial* m = mScene.get<SceneMaterial>(e)) images.push_back(m->albedoImage);
    ASSERT_EQ(images.size(), 3u);
    ASSERT_TRUE(images[0] && images[1] && images[2]);
    EXPECT_EQ(images[0], images[1]) << "one decoded image per file";
    EXPECT_EQ(images[0]->rgba, checker.rgba);
    EXPECT_EQ(images[2]->rgba, (std::vector<uint8_t>{10, 20, 30, 255}));

    mScene.updateTransforms(0.0, 0.0);
    SceneView view;
    view.sunDirection = glm::vec3(0.0f, 1.0f, 0.0f);
    RenderSettings settings;
    auto reference = referenceSceneOf(mScene, view, settings);
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    ASSERT_EQ(reference->meshes.size(), 3u);
    const ReferenceTexture* checkerTexture = nullptr;
    size_t checkerUsers = 0;
    for (const ReferenceMesh& m : reference->meshes) {
        ASSERT_TRUE(m.material.baseColorTexture);
        if (&m.material.baseColorTexture->image() != images[0].get()) continue;
        checkerTexture = m.material.baseColorTexture.get();
        ++checkerUsers;
    }
    EXPECT_EQ(checkerUsers, 2u) << "the two materials on checker.png trace the GPU's texels";
    ASSERT_TRUE(checkerTexture);
    // Texel (1, 0) is green: sampled at its centre, decoded from sRGB.
    const glm::vec4 green = checkerTexture->sample({0.75f, 0.25f});
    EXPECT_NEAR(green.g, 1.0f, 1e-5f);
    EXPECT_NEAR(green.r, 0.0f, 1e-5f);
    releaseScene(*loaded, mScene, *mRender);
    for (TextureHandle t : textures) mRender->destroy(t);
}

TEST_F(SceneInstantiation, MissingTextureFailsAndLeavesNothingBehind) {
    createRender(64, 64);
    TempDir dir;
    Image8 checker{.width = 2, .height = 2, .rgba = std::vector<uint8_t>(16, 200)};
    ASSERT_TRUE(writePng(dir.path() + "/checker.png", checker).ok());
    const Entity existing = mScene.createEntity("the current scene");
    const size_t resources = mRender->liveResourceCount();
    const size_t entities = mScene.entityCount();

    std::vector<TextureHandle> textures;
    auto failed = instantiateScene(texturedScene("missing.png"), dir.path(), mScene, *mRender, mLog, textures);
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().message.rfind("scene 'textured': /materials/2/albedoTexture: ", 0), 0u)
        << failed.error().message;
    EXPECT_NE(failed.error().message.find("missing.png"), std::string::npos) << failed.error().message;
    EXPECT_EQ(mRender->liveResourceCount(), resources);
    EXPECT_EQ(mScene.entityCount(), entities);
    EXPECT_TRUE(mScene.isAlive(existing));
    EXPECT_TRUE(textures.empty());

    auto loaded = instantiateScene(texturedScene("checker.png"), dir.path(), mScene, *mRender, mLog, textures);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(textures.size(), 1u) << "one file read once, shared by the materials";
    EXPECT_EQ(loaded->meshes.size(), 1u) << "identical primitives share a mesh";
    renderOnce(loaded->camera, RenderSettings{}, {});
    releaseScene(*loaded, mScene, *mRender);
    for (TextureHandle t : textures) mRender->destroy(t);
    EXPECT_EQ(mRender->liveResourceCount(), resources);
    EXPECT_EQ(mScene.entityCount(), entities);
}

TEST_F(SceneInstantiation, MissingOrBrokenModelsFailNamingTheEntityAndLeaveNothingBehind) {
    createRender(64, 64);
    const Entity existing = mScene.createEntity("the current scene");
    const size_t resources = mRender->liveResourceCount();
    const size_t entities = mScene.entityCount();
    for (const std::string& model : {std::string("robot.gltf"), kAssimpModels + "IndexOutOfRange/IndexOutOfRange.gltf"}) {
        SceneDescription d;
        d.name = "models";
        d.entities = {EntityDescription{.name = "group", .position = {1, 2, 3}},
                      EntityDescription{.name = "robot", .parent = 0, .model = model}};
        d.entities[0].primitive = PrimitiveDescription{};
        std::vector<TextureHandle> textures;
        auto failed = instantiateScene(d, "/nonexistent-dir", mScene, *mRender, mLog, textures);
        ASSERT_FALSE(failed.ok()) << model;
        EXPECT_EQ(failed.error().message.rfind("scene 'models': /entities/1 ('robot')/model: ", 0), 0u)
            << failed.error().message;
        EXPECT_EQ(mRender->liveResourceCount(), resources) << model;
        EXPECT_EQ(mScene.entityCount(), entities) << model;
        EXPECT_TRUE(mScene.isAlive(existing));
    }
}

TEST_F(SceneInstantiation, ModelsLoadUnderTheirEntityWithTheirOverrides) {
    createRender(64, 64);
    const size_t resources = mRender->liveResourceCount();
    const size_t entities = mScene.entityCount();
    SceneDescription d;
    d.name = "models";
    d.materials = {MaterialDescription{.name = "green", .baseColor = {0.1f, 0.8f, 0.1f}}};
    EntityDescription box{.name = "box", .position = {1, 2, 3}, .model = kAssimpModels + "BoxTextured-glTF/BoxTextured.gltf"};
    // BoxTextured: node 0 (a Y-up to Z-up rotation) holds node 1, the mesh.
    box.overrides = {ModelNodeOverride{.node = 1, .transform = true, .position = {0, 5, 0}, .material = 0},
                     ModelNodeOverride{.node = 7, .nodeName = "gone", .visible = false}};
    d.entities = {box, EntityDescription{.name = "after", .parent = 0}};
    const uint64_t warnings = mLog.count(LogLevel::Warning);
    std::vector<TextureHandle> textures;
    auto loaded = instantiateScene(d, "", mScene, *mRender, mLog, textures);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(mLog.count(LogLevel::Warning), warnings + 1) << "the override of a node the model does not have";
    const Entity root = loaded->entities[0];
    ASSERT_TRUE(mScene.has<SceneModel>(root));
    EXPECT_FALSE(mScene.has<SceneModelNode>(root));
    std::vector<Entity> nodes;
    for (Entity e : loaded->entities)
        if (mScene.has<SceneModelNode>(e)) nodes.push_back(e);
    ASSERT_EQ(nodes.size(), 2u);
    EXPECT_EQ(mScene.parent(nodes[0]), root);
    EXPECT_EQ(mScene.parent(nodes[1]), nodes[0]);
    const Entity after = loaded->entities.back() == loaded->sun ? loaded->entities[loaded->entities.size() - 3] : Entity{};
    EXPECT_EQ(mScene.name(after), "after");
    EXPECT_EQ(mScene.parent(after), root);
    ASSERT_TRUE(mScene.has<Render>(nodes[1]));
    EXPECT_EQ(mScene.get<Transform>(nodes[1])->position, glm::vec3(0, 5, 0));
    ASSERT_TRUE(mScene.has<SceneMaterial>(nodes[1]));
    EXPECT_EQ(mScene.get<SceneMaterial>(nodes[1])->desc.name, "green");
    EXPECT_EQ(mScene.get<Render>(nodes[1])->material, loaded->materials[0]);
    renderOnce(loaded->camera, RenderSettings{}, {});
    releaseScene(*loaded, mScene, *mRender);
    for (TextureHandle t : textures) mRender->destroy(t);
    EXPECT_EQ(mRender->liveResourceCount(), resources);
    EXPECT_EQ(mScene.entityCount(), entities);
}

} // namespace
} // namespace penumbra
