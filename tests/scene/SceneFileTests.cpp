// SPDX-License-Identifier: MIT
// Scene files: parsing, error locations, round trips, limits and the atomic save (CPU only).
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/render/Material.h"
#include "scene/SafeFileIo.h"
#include "scene/SceneFile.h"
#include "scene/SceneSettings.h"
#include "scene/SceneTestSupport.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

namespace penumbra {
namespace {

constexpr const char* kHeader = R"("format": "penumbra-scene", "version": 1)";

std::string scene(const std::string& body = "") {
    return std::string("{") + kHeader + (body.empty() ? "" : ", " + body) + "}";
}

std::string errorOf(const std::string& json) {
    auto r = parseScene(json, "x.json");
    return r.ok() ? "(parsed)" : r.error().message;
}

SceneDescription richScene() {
    SceneDescription d;
    d.name = "rich \"scene\" / ~ ünïcode";
    d.settings = {{"shadow.resolution", "2048"}, {"sun.color", "1,0.9,0.8"}, {"sky.enabled", "false"},
                  {"post.exposure", "0.5"},      {"odd", "0.50"},              {"lead", "007"},
                  {"tiny", "1e-07"},             {"a/b~c", "text with \"quotes\""}};
    d.camera = {.focus = {0.1f, -2.5f, 3.0f}, .distance = 12.5f, .yawDeg = -33.3f, .pitchDeg = -89.0f};
    MaterialDescription plain;
    plain.name = "plain";
    MaterialDescription fancy{.name = "fancy",
                              .baseColor = {0.1f, 1e-7f, 3.0f},
                              .opacity = 0.25f,
                              .specular = 0.7f,
                              .shininess = 100.5f,
                              .emissive = 2.0f,
                              .albedoTexture = "textures/a b.png",
                              .cull = MaterialCull::None,
                              .blend = MaterialBlend::Alpha};
    MaterialDescription front{.name = "front", .cull = MaterialCull::Front};
    MaterialDescription leaves{.name = "leaves", .blend = MaterialBlend::Mask, .alphaCutoff = 0.3f};
    d.materials = {plain, fancy, front, leaves};

    EntityDescription root{.name = "root", .position = {1.0f / 3.0f, 2e-5f, -7.0f}};
    root.rotationDegrees = glm::vec3(10.0f, -45.5f, 180.0f);
    EntityDescription child{.name = "child", .parent = 0, .rotation = glm::quat(0.5f, 0.5f, -0.5f, 0.5f),
                            .scale = {0.5f, 2.0f, 3.25f}, .material = 1, .castShadows = false};
    child.primitive = PrimitiveDescription{.kind = PrimitiveKind::Sphere, .radius = 0.75f, .segments = 7, .rings = 5};
    EntityDescription cube{.name = "cube", .parent = 1, .material = 0};
    cube.primitive = PrimitiveDescription{.kind = PrimitiveKind::Cube, .size = 2.5f};
    EntityDescription plane{.name = "plane", .material = 2};
    plane.primitive = PrimitiveDescription{.kind = PrimitiveKind::Plane, .sizeX = 3, .sizeZ = 4, .subdivisions = 9};
    EntityDescription quad{.name = "quad"};
    quad.primitive = PrimitiveDescription{.kind = PrimitiveKind::Quad, .sizeX = 1.5f, .sizeY = 0.5f};
    EntityDescription terrain{.name = "terrain"};
    terrain.primitive = PrimitiveDescription{.kind = PrimitiveKind::Heightmap, .cellsX = 7, .cellsZ = 3,
                                             .heightScale = -0.5f};
    terrain.primitive->sizeX = 10.0f;
    terrain.primitive->sizeZ = 20.0f;
    terrain.primitive->height = {.name = "waves", .waves = {{1.2f, {9, 0}, {0, 7}}, {0.6f, {17, 17}, {0, 0}}}};
    EntityDescription model{.name = "model", .model = "models/x.gltf"};
    model.overrides = {ModelNodeOverride{.node = 2, .nodeName = "arm", .transform = true, .position = {1, 0, 0},
                                         .rotationDegrees = glm::vec3(0, 90, 0), .scale = {2, 2, 2}},
                       ModelNodeOverride{.node = 3, .primitive = 1, .material = 1, .visible = false,
                                         .castShadows = false}};
    EntityDescription lamp{.name = "lamp", .parent = 0, .hasTransform = false};
    lamp.light = LightDescription{.type = LightKind::Spot, .color = {1, 0.5f, 0.25f}, .intensity = 7.5f,
                                  .range = 12, .innerConeRadians = 0.25f, .outerConeRadians = 0.625f};
    EntityDescription eye{.name = "eye"};
    eye.camera = CameraComponentDescription{.verticalFovRadians = 0.75f, .nearPlane = 0.125f, .farPlane = 250};
    d.entities = {root, child, cube, plane, quad, terrain, model, lamp, eye};
    return d;
}

TEST(SceneFile, RoundTripKeepsEveryWrittenField) {
    const SceneDescription d = richScene();
    const std::string text = serializeScene(d);
    auto back = parseScene(text, "rich.json");
    ASSERT_TRUE(back.ok()) << back.error().message << "\n" << text;
    EXPECT_TRUE(back->warnings.empty());
    EXPECT_EQ(back->version, kSceneFormatVersion);
    EXPECT_EQ(back->name, d.name);
    EXPECT_EQ(back->settings, d.settings);
    EXPECT_EQ(back->camera, d.camera);
    EXPECT_EQ(back->materials, d.materials);
    ASSERT_EQ(back->entities.size(), d.entities.size());
    for (size_t i = 0; i < d.entities.size(); ++i) EXPECT_TRUE(back->entities[i] == d.entities[i]) << "entity " << i;
    EXPECT_EQ(serializeScene(*back), text) << "serializing is not stable";
}

TEST(SceneFile, SettingsAreWrittenAsNumbersAndBooleansOnlyWhenTheyReadBackTheSame) {
    const std::string text = serializeScene(richScene());
    EXPECT_NE(text.find(R"("shadow.resolution": 2048)"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("sky.enabled": false)"), std::string::npos);
    EXPECT_NE(text.find(R"("post.exposure": 0.5)"), std::string::npos);
    EXPECT_NE(text.find(R"("odd": "0.50")"), std::string::npos);
    EXPECT_NE(text.find(R"("lead": "007")"), std::string::npos);
    EXPECT_NE(text.find(R"("sun.color": "1,0.9,0.8")"), std::string::npos);
}

TEST(SceneFile, SettingValuesBecomeParameterText) {
    auto d = parseScene(scene(R"("settings": {"shadow.resolution": 2048, "sun.color": [1, 0.9, 0.8],
        "sky.enabled": false, "tonemap.operator": "aces", "post.exposure": 0.5, "a": 1e-7, "b": 2048.0})"),
                        "s.json");
    ASSERT_TRUE(d.ok()) << d.error().message;
    const std::vector<std::pair<std::string, std::string>> expected{
        {"shadow.resolution", "2048"}, {"sun.color", "1,0.9,0.8"}, {"sky.enabled", "false"},
        {"tonemap.operator", "aces"},  {"post.exposure", "0.5"},   {"a", "1e-07"},
        {"b", "2048"}};
    EXPECT_EQ(d->settings, expected);
}

TEST(SceneFile, SettingsApplyAllOrNothing) {
    ParameterRegistry registry;
    float exposure = 0.0f;
    int resolution = 1024;
    registry.addFloat("post.exposure", &exposure, -20.0f, 20.0f);
    registry.addInt("shadow.resolution", &resolution, 256, 8192);
    SceneDescription d;
    d.settings = {{"post.exposure", "1.5"}, {"shadow.resolution", "2048"}};
    ASSERT_TRUE(applySceneSettings(d, registry, "s.json").ok());
    EXPECT_EQ(exposure, 1.5f);
    EXPECT_EQ(resolution, 2048);

    d.settings = {{"post.exposure", "-3"}, {"shadow.resolution", "99999"}};
    Status bad = applySceneSettings(d, registry, "s.json");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message.rfind("s.json: /settings/shadow.resolution: ", 0), 0u) << bad.error().message;
    EXPECT_EQ(exposure, 1.5f) << "the setting applied before the bad one was not put back";

    d.settings = {{"post.exposure", "2"}, {"post.exposur", "1"}};
    Status unknown = applySceneSettings(d, registry, "s.json");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("/settings/post.exposur: unknown parameter (did you mean post.exposure"),
              std::string::npos)
        << unknown.error().message;
    EXPECT_EQ(exposure, 1.5f);
}

TEST(SceneFile, BuiltInSceneFilesAreInCanonicalForm) {
    for (const char* name : {"default", "terrain"}) {
        const std::string path = std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/" + name + ".json";
        auto d = loadSceneFile(path);
        ASSERT_TRUE(d.ok()) << d.error().message;
        EXPECT_TRUE(d->warnings.empty());
        EXPECT_EQ(d->name, name);
        EXPECT_EQ(serializeScene(*d), readText(path)) << path << " differs from what the serializer writes";
    }
}

TEST(SceneFile, SyntaxErrorsNameLineAndColumn) {
    EXPECT_EQ(errorOf("").rfind("x.json:1:1: ", 0), 0u) << errorOf("");
    EXPECT_EQ(errorOf(R"({"a": 1,})").rfind("x.json:1:9: ", 0), 0u) << errorOf(R"({"a": 1,})");
    const std::string multiLine = "{\n  \"format\": \"penumbra-scene\",\n  \"version\": 1,\n  \"name\": tru\n}";
    EXPECT_EQ(errorOf(multiLine).rfind("x.json:4:13: ", 0), 0u) << errorOf(multiLine);
    EXPECT_NE(errorOf(multiLine).find("invalid literal"), std::string::npos) << errorOf(multiLine);
    EXPECT_EQ(errorOf("{\n\"é\": \"ü\" x").rfind("x.json:2:10: ", 0), 0u) << errorOf("{\n\"é\": \"ü\" x");
    EXPECT_EQ(errorOf("{\"a\": \"unterminated").rfind("x.json:1:", 0), 0u);
    EXPECT_EQ(errorOf(R"({"format": "penumbra-scene", "version": 1, "version": 2})"),
              "x.json:1:44: duplicate key \"version\"");
    // Beyond double range: nlohmann would give no position, so the pre-scan finds it.
    EXPECT_EQ(errorOf("{\n  \"a\": [0, -1e999]}"), "x.json:2:12: number -1e999 is out of range");
    EXPECT_EQ(errorOf(scene(R"("name": "1e999")")), "(parsed)") << "numbers inside strings are text";
}

struct ErrorCase {
    std::string json;
    std::string message;
};

TEST(SceneFile, ContentErrorsNameTheJsonPointer) {
    const std::string entity = R"("materials": [{}], "entities": [)";
    const std::vector<ErrorCase> cases{
        {"[1]", "x.json: /: expected an object, got an array"},
        {R"({"version": 1})", "x.json: /format: required key is missing (scene files start with \"format\": \"penumbra-scene\")"},
        {R"({"format": "gltf", "version": 1})", "x.json: /format: expected \"penumbra-scene\", got \"gltf\""},
        {R"({"format": "penumbra-scene"})", "x.json: /version: required key is missing"},
        {R"({"format": "penumbra-scene", "version": "1"})", "x.json: /version: expected an integer in [1, 2147483647], got \"1\""},
        {R"({"format": "penumbra-scene", "version": 0})", "x.json: /version: expected an integer in [1, 2147483647], got 0"},
        {scene(R"("name": 12)"), "x.json: /name: expected a string, got 12"},
        {scene(R"("settings": [1])"), "x.json: /settings: expected an object of \"key\": value, got an array"},
        {scene(R"("settings": {"a/b": {}})"), "x.json: /settings/a~1b: expected a string, number, boolean or array of up to 4 numbers, got an object"},
        {scene(R"("camera": {"pitchDegrees": 100})"), "x.json: /camera/pitchDegrees: expected a finite number in [-90, 90], got 100"},
        {scene(R"("camera": {"distance": 0})"), "x.json: /camera/distance: expected a finite number in (0, 1000000], got 0"},
        {scene(R"("materials": {})"), "x.json: /materials: expected an array of at most 4096 items, got an object"},
        {scene(R"("materials": [{"opacity": 2}])"), "x.json: /materials/0/opacity: expected a finite number in [0, 1], got 2"},
        {scene(R"("materials": [{}, {"cull": "sideways"}])"), "x.json: /materials/1/cull: expected one of \"back\", \"none\", \"front\", got \"sideways\""},
        {scene(R"("materials": [{"baseColor": [1, 1]}])"), "x.json: /materials/0/baseColor: expected an array of 3 finite numbers, got an array"},
        {scene(entity + R"({"transform": {"position": [0, "1", 0]}}])"), "x.json: /entities/0/transform/position: expected an array of 3 finite numbers"},
        {scene(entity + R"({"transform": {"position": [0, 1e39, 0]}}])"), "x.json: /entities/0/transform/position: expected an array of 3 finite numbers"},
        {scene(entity + R"({}, {}, {}, {"transform": {"scale": [1, -2, 1]}}])"), "x.json: /entities/3/transform/scale/1: expected a finite number > 0, got -2"},
        {scene(entity + R"({"transform": {"rotation": [0, 0, 0, 0]}}])"), "x.json: /entities/0/transform/rotation: expected a quaternion [w, x, y, z] of non-zero length"},
        {scene(entity + R"({"transform": {"rotation": [1, 0, 0, 0], "rotationDegrees": [0, 0, 0]}}])"), "x.json: /entities/0/transform/rotation: give either \"rotation\" (quaternion w, x, y, z) or \"rotationDegrees\", not both"},
        {scene(entity + R"({"primitive": {}}])"), "x.json: /entities/0/primitive/kind: required key is missing"},
        {scene(entity + R"({"primitive": {"kind": "torus"}}])"), "x.json: /entities/0/primitive/kind: expected one of \"cube\", \"sphere\", \"plane\", \"quad\", \"heightmap\", got \"torus\""},
        {scene(entity + R"({"primitive": {"kind": "cube", "size": 0}}])"), "x.json: /entities/0/primitive/size: expected a finite number in (0, 1000000], got 0"},
        {scene(entity + R"({"primitive": {"kind": "sphere", "segments": 5000}}])"), "x.json: /entities/0/primitive/segments: expected an integer in [3, 1024], got 5000"},
        {scene(entity + R"({"primitive": {"kind": "sphere", "rings": 2.5}}])"), "x.json: /entities/0/primitive/rings: expected an integer in [2, 1024], got 2.5"},
        {scene(entity + R"({"primitive": {"kind": "heightmap", "cells": [4, 0]}}])"), "x.json: /entities/0/primitive/cells/1: expected an integer in [1, 2048], got 0"},
        {scene(entity + R"({"primitive": {"kind": "heightmap", "height": {"function": "waves"}}}])"), "x.json: /entities/0/primitive/height/waves: required key is missing"},
        {scene(entity + R"({"primitive": {"kind": "heightmap", "height": {"function": "waves", "waves": [{"sin": [1]}]}}}])"), "x.json: /entities/0/primitive/height/waves/0/sin: expected an array of 2 finite numbers, got an array"},
        {scene(entity + R"({"parent": 0}])"), "x.json: /entities/0/parent: expected -1 (there is no earlier entity to refer to), got 0"},
        {scene(entity + R"({}, {"parent": 1}])"), "x.json: /entities/1/parent: expected -1 or the index of an earlier entity (0 to 0), got 1"},
        {scene(entity + R"({"material": 3}])"), "x.json: /entities/0/material: expected -1 or the index of a material (0 to 0), got 3"},
        {scene(R"("entities": [{"material": 0}])"), "x.json: /entities/0/material: expected -1 (there is no material to refer to), got 0"},
        {scene(entity + R"({"castShadows": "yes"}])"), "x.json: /entities/0/castShadows: expected true or false, got \"yes\""},
        {scene(entity + R"({"model": 3}])"), "x.json: /entities/0/model: expected a string, got 3"},
        {scene(entity + R"(7])"), "x.json: /entities/0: expected an object, got 7"},
    };
    for (const ErrorCase& c : cases) EXPECT_EQ(errorOf(c.json), c.message) << c.json;
}

TEST(SceneFile, UnknownKeysAreWarningsWithTheirPointer) {
    auto d = parseScene(scene(R"("colour": 1, "entities": [{"transform": {"positon": [1, 2, 3]}},
        {"primitive": {"kind": "cube", "radius": 2}}])"),
                        "x.json");
    ASSERT_TRUE(d.ok()) << d.error().message;
    const std::vector<std::string> expected{"x.json: /entities/0/transform/positon: unknown key, ignored",
                                            "x.json: /entities/1/primitive/radius: unknown key, ignored",
                                            "x.json: /colour: unknown key, ignored"};
    EXPECT_EQ(d->warnings, expected);
}

TEST(SceneFile, NewerVersionIsRefusedBeforeAnythingElse) {
    const std::string newer = R"({"format": "penumbra-scene", "version": 7, "entities": "a newer layout"})";
    const std::string upTo = "this build reads up to " + std::to_string(kSceneFormatVersion);
    EXPECT_EQ(errorOf(newer), "x.json: written by a newer Penumbra: version 7, " + upTo);
    TempDir dir;
    const std::string path = dir.path() + "/newer.json";
    writeText(path, newer);
    auto loaded = loadSceneFile(path);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().message, path + ": written by a newer Penumbra: version 7, " + upTo);
}

// Version 1 knew Blinn-Phong only: its materials get the roughness their shininess stands for;
// version 2 files say what they mean, and leave out what keeps its default.
TEST(SceneFile, VersionOneMaterialsMigrateToThePhysicallyBasedModel) {
    auto v1 = parseScene(scene(R"("materials": [{"shininess": 64, "specular": 0.7}, {}])"), "x.json");
    ASSERT_TRUE(v1.ok()) << v1.error().message;
    EXPECT_EQ(v1->version, 1);
    EXPECT_FLOAT_EQ(v1->materials[0].roughness, roughnessFromShininess(64.0f));
    EXPECT_NEAR(v1->materials[0].roughness, 0.4172f, 1e-4f); // (2 / 66)^(1/4)
    EXPECT_FLOAT_EQ(v1->materials[1].roughness, roughnessFromShininess(32.0f));
    EXPECT_EQ(v1->materials[0].metallic, 0.0f);
    EXPECT_EQ(v1->materials[0].specular, 0.7f);
    auto v2 = parseScene(R"({"format": "penumbra-scene", "version": 2, "materials": [{"shininess": 64},
                          {"metallic": 1, "roughness": 0.25, "occlusion": 0.5}]})",
                         "x.json");
    ASSERT_TRUE(v2.ok()) << v2.error().message;
    EXPECT_EQ(v2->materials[0].roughness, 0.5f);
    EXPECT_EQ(v2->materials[1].metallic, 1.0f);
    EXPECT_EQ(v2->materials[1].roughness, 0.25f);
    EXPECT_EQ(v2->materials[1].occlusion, 0.5f);
    EXPECT_EQ(errorOf(scene(R"("materials": [{"roughness": 1.5}])")),
              "x.json: /materials/0/roughness: expected a finite number in [0, 1], got 1.5");
}

TEST(SceneFile, SaveRefusesToOverwriteANewerFile) {
    TempDir dir;
    const std::string path = dir.path() + "/newer.json";
    const std::string newer = R"({"format": "penumbra-scene", "version": 7})";
    writeText(path, newer);
    Status s = saveSceneFileAtomic(path, richScene());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message,
              path + ": not overwriting it: written by a newer Penumbra: version 7, this build reads up to " +
                  std::to_string(kSceneFormatVersion));
    EXPECT_EQ(readText(path), newer);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"newer.json"});
}

TEST(SceneFile, NestingDepthIsCappedBeforeParsing) {
    const auto nested = [](size_t depth) {
        return scene("\"deep\": " + std::string(depth, '[') + std::string(depth, ']'));
    };
    auto ok = parseScene(nested(kMaxSceneNestingDepth - 1), "x.json"); // the root object is one level
    EXPECT_TRUE(ok.ok()) << ok.error().message;
    // 51 characters precede the first '['; the one that opens level 65 is the 64th.
    EXPECT_EQ(errorOf(nested(kMaxSceneNestingDepth)), "x.json:1:" + std::to_string(51 + kMaxSceneNestingDepth) +
                                                          ": nested deeper than 64 levels");
    EXPECT_NE(errorOf(nested(1000000)).find("nested deeper than 64 levels"), std::string::npos);
    // Brackets inside strings do not count.
    EXPECT_TRUE(parseScene(scene("\"name\": \"" + std::string(1000, '[') + "\""), "x.json").ok());
}

TEST(SceneFile, SizeIsCapped) {
    const std::string big = scene("\"name\": \"" + std::string(kMaxSceneFileBytes, 'a') + "\"");
    EXPECT_EQ(errorOf(big), "x.json: " + std::to_string(big.size()) + " bytes, more than the 16 MiB a scene file may have");
    TempDir dir;
    const std::string path = dir.path() + "/big.json";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, off_t(kMaxSceneFileBytes) + 1), 0); // sparse: cheap to make
    ::close(fd);
    auto r = loadSceneFile(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, path + ": " + std::to_string(kMaxSceneFileBytes + 1) + " bytes, more than the 16 MiB allowed");
}

TEST(SceneFile, LoadAcceptsOnlyRegularFiles) {
    TempDir dir;
    auto missing = loadSceneFile(dir.path() + "/missing.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message, dir.path() + "/missing.json: cannot open: No such file or directory");
    auto folder = loadSceneFile(dir.path());
    ASSERT_FALSE(folder.ok());
    EXPECT_EQ(folder.error().message, dir.path() + ": is a folder, not a file");
    const std::string fifo = dir.path() + "/fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto pipe = loadSceneFile(fifo); // must not block waiting for a writer
    ASSERT_FALSE(pipe.ok());
    EXPECT_EQ(pipe.error().message, fifo + ": not a regular file");
}

// Damaged copies of a real file (bytes changed, inserted, removed, cut short) never crash or
// throw; each either parses or names a place.
TEST(SceneFile, DamagedFilesAreRefusedCleanly) {
    const std::string original = readText(std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/default.json");
    ASSERT_FALSE(original.empty());
    std::mt19937 random(1234);
    std::string alphabet = "{}[]\",:-+.eE0123456789 \n\\/\x80\xfftfnul";
    alphabet.push_back('\0');
    size_t refused = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string text = original;
        const int edits = 1 + int(random() % 4);
        for (int k = 0; k < edits && !text.empty(); ++k) {
            const size_t at = random() % text.size();
            const char c = alphabet[random() % alphabet.size()];
            switch (random() % 4) {
            case 0: text[at] = c; break;
            case 1: text.insert(text.begin() + long(at), c); break;
            case 2: text.erase(at, 1 + random() % 8); break;
            default: text.resize(at); break;
            }
        }
        auto r = parseScene(text, "damaged.json");
        if (!r.ok()) {
            ++refused;
            EXPECT_EQ(r.error().message.rfind("damaged.json:", 0), 0u) << r.error().message;
        }
    }
    EXPECT_GT(refused, 1000u);
}

} // namespace
} // namespace penumbra
