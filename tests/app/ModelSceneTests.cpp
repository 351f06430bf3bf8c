// SPDX-License-Identifier: MIT
// glTF models built as scenes (headless lavapipe, validation on): the sample models of the
// Debian package assimp-testmodels render framed and textured, malformed ones fail or load with
// warnings, and a failed load leaves the current scene as it was.
#include "app/CameraController.h"
#include "app/ModelInstantiator.h"
#include "app/SceneLoader.h"
#include "scene/SceneTestSupport.h"
#include "support/HeadlessFixture.h"
#include "support/ImageCompare.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

namespace penumbra {
namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2/";

struct ModelCase {
    const char* path;      // under kModels
    bool texturedGreen;    // shows CesiumLogoFlat.png, whose hills are the only green in view
};

void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.path; }

// The texture's hills: clearly green, unlike the sky, the white box and grey shading.
bool textureGreen(const uint8_t* p) { return p[1] > 40 && p[1] > p[0] + 15 && p[1] > p[2] + 25; }

size_t countGreen(const Image8& image) {
    size_t n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) n += textureGreen(image.pixel(x, y));
    return n;
}

// Pixels of the top and bottom rows that differ from the background: the framing keeps them clear.
size_t edgePixelsCovered(const Image8& image, const Image8& background) {
    size_t n = 0;
    for (uint32_t y : {0u, image.height - 1})
        for (uint32_t x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(image.pixel(x, y)[c]) - int(background.pixel(x, y)[c])) > 12) {
                    ++n;
                    break;
                }
    return n;
}

class ModelScene : public HeadlessRenderTest {
protected:
    // Renders the loaded model from its framing camera, then the same view without its draws.
    void renderWithBackground(const LoadedScene& loaded, Image8& image, Image8& background) {
        RenderSettings settings;
        CameraController camera;
        camera.setOrbit(loaded.focus, loaded.distance, loaded.yawDeg, loaded.pitchDeg);
        camera.apply(*mScene.get<Transform>(loaded.camera));
        aimSun(mScene, loaded.sun, sunDirection(settings.sun), settings.sun.color, settings.sun.intensity);
        renderOnce(loaded.camera, settings, {.display = true});
        image = mRender->capturedDisplay();
        for (Entity e : loaded.entities) mScene.remove<Render>(e);
        renderOnce(loaded.camera, settings, {.display = true});
        background = mRender->capturedDisplay();
    }
};

class SampleModel : public ModelScene, public ::testing::WithParamInterface<ModelCase> {};

TEST_P(SampleModel, LoadsFramedAndRendersValidationClean) {
    createRender(128, 96);
    const size_t resources = mRender->liveResourceCount();
    const std::string path = kModels + GetParam().path;
    auto loaded = instantiateModel(path, mScene, *mRender, mLog);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->name, path);
    EXPECT_EQ(mScene.entityCount(), loaded->entities.size());
    EXPECT_EQ(mScene.name(loaded->camera), "Camera");
    EXPECT_EQ(mScene.name(loaded->sun), "Sun");
    EXPECT_FALSE(loaded->meshes.empty());
    EXPECT_EQ(loaded->yawDeg, 35.0f);
    EXPECT_EQ(loaded->pitchDeg, -25.0f);

    Image8 image, background;
    renderWithBackground(*loaded, image, background);
    std::string file = GetParam().path;
    for (char& ch : file)
        if (ch == '/' || ch == '.') ch = '_';
    EXPECT_TRUE(writePng(outDir() + "/model_" + file + ".png", image).ok());
    const CompareResult diff = compareImages(image, background, 12);
    const size_t pixels = size_t(image.width) * image.height;
    // The bounding sphere fills 70 % of the height; long or flat models cover much less of it.
    EXPECT_GT(diff.pixelsOver, pixels / 20) << "the model covers too little of the view";
    EXPECT_EQ(edgePixelsCovered(image, background), 0u) << "the model reaches the top or bottom edge";
    const size_t green = countGreen(image), greenBackground = countGreen(background);
    std::printf("[model] %s: %llu of %zu pixels differ from the background, %zu texture-green pixels, "
                "%zu meshes, %zu materials, %zu textures\n",
                GetParam().path, static_cast<unsigned long long>(diff.pixelsOver), pixels, green,
                loaded->meshes.size(), loaded->materials.size(), loaded->textures.size());
    EXPECT_EQ(greenBackground, 0u);
    if (GetParam().texturedGreen) {
        EXPECT_EQ(loaded->textures.size(), 1u);
        EXPECT_GT(green, pixels / 50) << "the base colour texture does not show";
    }

    releaseScene(*loaded, mScene, *mRender);
    EXPECT_EQ(mScene.entityCount(), 0u);
    EXPECT_EQ(mRender->liveResourceCount(), resources);
}

INSTANTIATE_TEST_SUITE_P(
    Assimp, SampleModel,
    ::testing::Values(ModelCase{"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", false},
                      ModelCase{"BoxTextured-glTF/BoxTextured.gltf", true},
                      ModelCase{"BoxTextured-glTF-Binary/BoxTextured.glb", true},
                      ModelCase{"BoxTextured-glTF-Embedded/BoxTextured.gltf", true},
                      ModelCase{"BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", true},
                      // KHR_technique_webgl keeps its texture in technique values the loader does not read.
                      ModelCase{"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", false},
                      ModelCase{"ClearCoat-glTF/ClearCoatTest.gltf", false}));

TEST_F(ModelScene, NodesBecomeNamedParentedEntities) {
    createRender(64, 48);
    auto loaded = instantiateModel(kModels + "ClearCoat-glTF/ClearCoatTest.gltf", mScene, *mRender, mLog);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->entities.size(), 33u + 2u); // every node, then Camera and Sun
    Entity sample, row;
    for (Entity e : loaded->entities) {
        if (mScene.name(e) == "BaseLayerSample") sample = e;
        if (mScene.name(e) == "R0_SimpleCoatTest") row = e;
    }
    ASSERT_TRUE(sample && row);
    EXPECT_EQ(mScene.parent(sample), row);
    EXPECT_EQ(mScene.get<Transform>(sample)->position, glm::vec3(-2.1f, 0.0f, 0.0f));
    EXPECT_EQ(mScene.get<Transform>(row)->position, glm::vec3(0.0f, 5.25f, 0.0f));
    EXPECT_TRUE(mScene.has<Render>(sample));
    EXPECT_FALSE(mScene.has<Render>(row));
    releaseScene(*loaded, mScene, *mRender);
}

// Two unit quads facing +Z, one at x = -0.7 and its mirror image (scale.x = -1) at x = +0.7; a
// child undoing the mirror; a two-primitive node; no material on the quad; a small blended quad.
void writeQuadModel(const std::string& dir) {
    const float positions[] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
    const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
    std::string bin(sizeof(positions) + sizeof(normals) + sizeof(indices), '\0');
    std::memcpy(bin.data(), positions, sizeof(positions));
    std::memcpy(bin.data() + 48, normals, sizeof(normals));
    std::memcpy(bin.data() + 96, indices, sizeof(indices));
    writeText(dir + "/quad.bin", bin);
    writeText(dir + "/quad.gltf", R"({
  "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1, 3, 4]}],
  "nodes": [{"name": "left", "mesh": 0, "translation": [-0.7, 0, 0]},
            {"name": "right", "mesh": 0, "translation": [0.7, 0, 0], "scale": [-1, 1, 1], "children": [2]},
            {"name": "unmirrored", "mesh": 0, "translation": [0, -5, 0], "scale": [-1, 1, 1]},
            {"name": "pair", "mesh": 1, "translation": [0, 0, 10]},
            {"name": "glass", "mesh": 2, "translation": [0, -0.95, 0], "scale": [0.5, 0.5, 0.5]}],
  "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]},
             {"name": "pair", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0},
                                             {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 1}]},
             {"name": "glass", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 2}]}],
  "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}},
                {"name": "blue", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 1, 1]}},
                {"name": "glass", "alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.2, 0.2, 0.5]}}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 48, "target": 34962},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 12, "target": 34963}],
  "buffers": [{"uri": "quad.bin", "byteLength": 108}]
})");
}

TEST_F(ModelScene, MirroredNodesStayVisibleAndLitLikeTheirOriginal) {
    createRender(128, 96);
    TempDir dir;
    writeQuadModel(dir.path());
    auto loaded = instantiateModel(dir.path() + "/quad.gltf", mScene, *mRender, mLog);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->entities.size(), 5u + 2u + 2u); // nodes, the pair's primitives, Camera and Sun
    std::map<std::string, Entity> byName;
    for (Entity e : loaded->entities) byName[std::string(mScene.name(e))] = e;
    const Render* left = mScene.get<Render>(byName["left"]);
    const Render* right = mScene.get<Render>(byName["right"]);
    const Render* unmirrored = mScene.get<Render>(byName["unmirrored"]);
    ASSERT_TRUE(left && right && unmirrored);
    EXPECT_NE(left->mesh, right->mesh) << "a mirrored draw needs the rewound mesh";
    EXPECT_EQ(left->mesh, unmirrored->mesh) << "two mirrors cancel";
    EXPECT_EQ(left->material, right->material);
    EXPECT_FALSE(mScene.has<Render>(byName["pair"]));
    const Entity first = byName["pair primitive 0"], second = byName["pair primitive 1"];
    ASSERT_TRUE(mScene.has<Render>(first) && mScene.has<Render>(second));
    EXPECT_EQ(mScene.parent(first), byName["pair"]);
    EXPECT_NE(mScene.get<Render>(first)->material, mScene.get<Render>(second)->material);
    EXPECT_EQ(loaded->meshes.size(), 5u);    // quad, quad mirrored, pair.0, pair.1, glass
    EXPECT_EQ(loaded->materials.size(), 4u); // default, red, blue, glass

    const Entity camera = addCamera({0, 0, 3}, {0, 0, 0}, 50.0f);
    aimSun(mScene, loaded->sun, {0.0f, 0.5f, 1.0f}, glm::vec3(1.0f), 0.8f); // unsaturated
    renderOnce(camera, RenderSettings{}, {.display = true});
    const Image8& image = mRender->capturedDisplay();
    EXPECT_TRUE(writePng(outDir() + "/model_quads.png", image).ok());
    const uint8_t* l = image.pixel(40, 48);
    const uint8_t* r = image.pixel(88, 48);
    const uint8_t* sky = image.pixel(64, 10);
    EXPECT_GT(std::abs(int(l[1]) - int(sky[1])), 20) << "the quad is not drawn";
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(int(l[c]), int(r[c]), 2) << "channel " << c;
    const uint8_t* glass = image.pixel(64, 80);
    const uint8_t* ground = image.pixel(4, 80);
    EXPECT_GT(int(glass[0]) - int(glass[1]), int(ground[0]) - int(ground[1]) + 10) << "the blended quad is not drawn";
    mScene.destroyEntity(camera);
    releaseScene(*loaded, mScene, *mRender);
}

TEST(ModelMaterial, MetallicRoughnessMapsOntoBlinnPhong) {
    const MaterialDesc rough = modelMaterialDesc(ModelMaterial{});
    EXPECT_EQ(rough.shininess, 2.0f);
    EXPECT_FLOAT_EQ(rough.specularStrength, 0.5f);
    EXPECT_EQ(rough.cull, CullMode::Back);
    EXPECT_EQ(rough.blend, BlendMode::Opaque);
    EXPECT_EQ(rough.emissive, 0.0f);
    const MaterialDesc glossy = modelMaterialDesc(ModelMaterial{.metallicFactor = 0.0f, .roughnessFactor = 0.0f});
    EXPECT_EQ(glossy.shininess, 2048.0f);
    EXPECT_FLOAT_EQ(glossy.specularStrength, 0.04f);
    const MaterialDesc mid = modelMaterialDesc(ModelMaterial{.roughnessFactor = 0.5f});
    EXPECT_FLOAT_EQ(mid.shininess, 30.0f);
    const MaterialDesc special = modelMaterialDesc(ModelMaterial{.baseColorFactor = {0.5f, 0.5f, 0.5f, 0.25f},
                                                                  .emissiveFactor = {1.0f, 1.0f, 1.0f},
                                                                  .alphaMode = AlphaMode::Blend,
                                                                  .doubleSided = true});
    EXPECT_EQ(special.baseColor, glm::vec4(0.5f, 0.5f, 0.5f, 0.25f));
    EXPECT_EQ(special.emissiveColor, glm::vec3(1.0f));
    EXPECT_EQ(special.emissive, 0.0f);
    EXPECT_EQ(special.blend, BlendMode::Alpha);
    EXPECT_TRUE(special.depthWrite) << "else the sky, drawn later, paints over it";
    EXPECT_EQ(special.cull, CullMode::None);
    const MaterialDesc masked = modelMaterialDesc(ModelMaterial{.alphaMode = AlphaMode::Mask, .alphaCutoff = 0.3f});
    EXPECT_EQ(masked.blend, BlendMode::Mask);
    EXPECT_FLOAT_EQ(masked.alphaCutoff, 0.3f);
}

TEST_F(ModelScene, MalformedModelsFailOrWarnAndLeaveTheCurrentSceneIntact) {
    createRender(128, 96);
    auto current = instantiateModel(kModels + "BoxTextured-glTF/BoxTextured.gltf", mScene, *mRender, mLog);
    ASSERT_TRUE(current.ok()) << current.error().message;
    const size_t entities = mScene.entityCount(), resources = mRender->liveResourceCount();
    struct Case {
        std::string path;
        bool mustComplain; // a known defect: an error or at least one warning
    };
    const std::vector<Case> cases = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", true},     {"IndexOutOfRange/AllIndicesOutOfRange.gltf", true},
        {"MissingBin/BoxTextured.gltf", true},              {"RecursiveNodes/RecursiveNodes.gltf", true},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", true},
        {"IncorrectVertexArrays/Cube.gltf", false},         {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", false},
        {"SchemaFailures/sceneWrongType.gltf", false},      {"TestNoRootNode/NoScene.gltf", false},
        {"TestNoRootNode/SceneWithoutNodes.gltf", false},   {"wrongTypes/badArray.gltf", false},
        {"wrongTypes/badExtension.gltf", false},            {"wrongTypes/badNumber.gltf", false},
        {"wrongTypes/badObject.gltf", false},               {"wrongTypes/badString.gltf", false},
        {"wrongTypes/badUint.gltf", false},                 {"BoxTextured-glTF/CesiumLogoFlat.png", true},
        {"does-not-exist/missing.glb", true},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path);
        const uint64_t warningsBefore = mLog.count(LogLevel::Warning);
        auto loaded = instantiateModel(kModels + c.path, mScene, *mRender, mLog);
        const uint64_t warnings = mLog.count(LogLevel::Warning) - warningsBefore;
        if (!loaded.ok()) {
            std::printf("[model] %s: error: %s\n", c.path.c_str(), loaded.error().message.c_str());
            EXPECT_FALSE(loaded.error().message.empty());
        } else {
            std::printf("[model] %s: loaded, %llu warning(s), %zu entities, %zu meshes\n", c.path.c_str(),
                        static_cast<unsigned long long>(warnings), loaded->entities.size(), loaded->meshes.size());
            if (c.mustComplain) {
                EXPECT_GT(warnings, 0u);
            }
            renderOnce(loaded->camera, RenderSettings{}, {});
            releaseScene(*loaded, mScene, *mRender);
        }
        EXPECT_EQ(mScene.entityCount(), entities);
        EXPECT_EQ(mRender->liveResourceCount(), resources);
        EXPECT_TRUE(mScene.isAlive(current->camera));
    }
    renderOnce(current->camera, RenderSettings{}, {});
    releaseScene(*current, mScene, *mRender);
}

TEST_F(ModelScene, SceneLoaderOpensModelsAndNamesTheOption) {
    createRender(64, 48);
    ParameterRegistry registry;
    SceneSource source{.path = "previous.json"};
    auto loaded = loadScene(kModels + "BoxTextured-glTF-Binary/BoxTextured.glb", mScene, *mRender, registry, mLog,
                            source);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_TRUE(source.path.empty()) << "a model is not a scene file to save back to";
    EXPECT_FALSE(source.description.has_value());
    releaseScene(*loaded, mScene, *mRender);
    auto failed = loadScene(kModels + "MissingBin/BoxTextured.gltf", mScene, *mRender, registry, mLog, source);
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().message.rfind("--scene: ", 0), 0u) << failed.error().message;
    EXPECT_EQ(mScene.entityCount(), 0u);
}

} // namespace
} // namespace penumbra
