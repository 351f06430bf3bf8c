// SPDX-License-Identifier: MIT
// Hostile glTF content: accessor ranges, types, node graphs, geometry repairs.
#include "assets/TriangleGltf.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using test::anyWarningContains;
using test::chainOfNodes;
using test::contains;
using test::loadTriangle;
using test::TempDir;
using test::triangleBin;
using test::TriangleGltf;

TEST(GltfHostile, AccessorRangeOverflowsAreCaught) {
    const std::string cases[] = {
        // count * 12 overflows 64 bits
        R"([{"bufferView":0,"componentType":5126,"count":4611686018427387904,"type":"VEC3"},)",
        // fits 64 bits, but stride * (count - 1) is far beyond the view (and beyond 32 bits)
        R"([{"bufferView":0,"componentType":5126,"count":1431655766,"type":"VEC3"},)",
        // byteOffset near SIZE_MAX: offset + span wraps around
        R"([{"bufferView":0,"byteOffset":18446744073709551600,"componentType":5126,"count":3,"type":"VEC3"},)",
    };
    for (const std::string& position : cases) {
        TempDir dir;
        TriangleGltf gltf;
        gltf.accessors = position + R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";
        Result<Model> model = loadTriangle(dir.path(), gltf);
        ASSERT_FALSE(model.ok()) << position;
        EXPECT_FALSE(model.error().message.empty());
    }
}

TEST(GltfHostile, ErrorNamesFileAccessorUseAndRange) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferViews =
        R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":4}])";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(
        model.error().message,
        "model.gltf: accessors[1] (indices of meshes[0].primitives[0]): byte range 0..6 exceeds bufferViews[1] "
        "length 4");
}

TEST(GltfHostile, BufferViewOutsideItsBuffer) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferViews =
        R"([{"buffer":0,"byteOffset":20,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "bufferViews[0] byte range 20..56 exceeds buffers[0] length 44"))
        << model.error().message;
}

TEST(GltfHostile, NodeCyclesAndSharedChildrenAreRejected) {
    const std::pair<std::string, std::string> cases[] = {
        {R"([{"children":[1],"mesh":0},{"children":[2]},{"children":[0]}])", "cycle"},
        {R"([{"children":[0],"mesh":0}])", "itself"},
        {R"([{"children":[2]},{"children":[2]},{"mesh":0}])", "two parents"},
        {R"([{"children":[1,1]},{"mesh":0}])", "twice"},
        {R"([{"children":[7]}])", "does not exist"},
    };
    for (const auto& [nodes, expected] : cases) {
        TempDir dir;
        TriangleGltf gltf;
        gltf.nodes = nodes;
        Result<Model> model = loadTriangle(dir.path(), gltf);
        ASSERT_FALSE(model.ok()) << nodes;
        EXPECT_TRUE(contains(model.error().message, expected)) << model.error().message;
    }
}

TEST(GltfHostile, SceneRootsMustBeRoots) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.nodes = R"([{"children":[1]},{"mesh":0}])";
    gltf.sceneNodes = "[1]";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "not a root node")) << model.error().message;
}

TEST(GltfHostile, DepthAndNodeCaps) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.nodes = chainOfNodes(100);
    Result<Model> deep = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(deep.ok());
    EXPECT_TRUE(contains(deep.error().message, "maxDepth")) << deep.error().message;

    GltfLoadOptions fewNodes;
    fewNodes.maxNodes = 10;
    fewNodes.maxDepth = 1000;
    Result<Model> many = loadTriangle(dir.path(), gltf, fewNodes);
    ASSERT_FALSE(many.ok());
    EXPECT_TRUE(contains(many.error().message, "maxNodes")) << many.error().message;
}

TEST(GltfHostile, HundredThousandDeepChainDoesNotOverflowTheStack) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.nodes = chainOfNodes(100000);
    Result<Model> capped = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(capped.ok());
    GltfLoadOptions options;
    options.maxDepth = 100000;
    Result<Model> model = loadTriangle(dir.path(), gltf, options);
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_EQ(model->nodes.size(), 100000u);
    EXPECT_EQ(model->nodes.back().parent, 99998);
}

TEST(GltfHostile, RequiredAndOptionalExtensions) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.extra =
        R"("extensionsUsed":["EXT_meshopt_compression"],"extensionsRequired":["EXT_meshopt_compression"],)";
    Result<Model> required = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(required.ok());
    EXPECT_TRUE(contains(required.error().message, "EXT_meshopt_compression")) << required.error().message;

    gltf.extra = R"("extensionsUsed":["EXT_future_thing"],)";
    Result<Model> optional = loadTriangle(dir.path(), gltf);
    ASSERT_TRUE(optional.ok()) << optional.error().message;
    EXPECT_TRUE(anyWarningContains(*optional, "EXT_future_thing"));
}

TEST(GltfHostile, SparseAccessors) {
    TempDir dir;
    TriangleGltf gltf;
    // No bufferView: zeros, then sparse values for elements 1 and 2 taken from the positions.
    gltf.accessors = R"([{"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":2,
        "indices":{"bufferView":1,"byteOffset":2,"componentType":5123},"values":{"bufferView":0,"byteOffset":12}}},
        {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_TRUE(model.ok()) << model.error().message;
    const MeshData& mesh = model->meshes[0].primitives.at(0).mesh;
    EXPECT_EQ(mesh.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 1, 0));

    gltf.accessors = R"([{"componentType":5126,"count":2,"type":"VEC3","sparse":{"count":2,
        "indices":{"bufferView":1,"byteOffset":2,"componentType":5123},"values":{"bufferView":0}}},
        {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";
    Result<Model> bad = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(contains(bad.error().message, "sparse.indices")) << bad.error().message;
}

TEST(GltfHostile, NonFiniteNormalsAreRegenerated) {
    TempDir dir;
    std::vector<uint8_t> bin = triangleBin();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    test::appendValues<float>(bin, {0, 0, 1, nan, 0, 1, 0, 0, 0});
    TriangleGltf gltf;
    gltf.byteLength = bin.size();
    gltf.attributes = R"({"POSITION":0,"NORMAL":2})";
    gltf.accessors = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
        {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
        {"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"}])";
    gltf.bufferViews = R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6},
                          {"buffer":0,"byteOffset":44,"byteLength":36}])";
    test::writeText(dir.file("model.gltf"), gltf.json());
    test::writeBytes(dir.file("triangle.bin"), bin);
    Result<Model> model = loadGltf(dir.file("model.gltf"));
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_TRUE(anyWarningContains(*model, "2 NORMAL value(s) non-finite or zero length"))
        << test::joined(model->warnings);
    EXPECT_EQ(test::modelProblem(*model), "");
}

TEST(GltfHostile, WrongAttributeTypesAndCounts) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.attributes = R"({"POSITION":0,"NORMAL":1})";
    Result<Model> wrongType = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(wrongType.ok());
    EXPECT_TRUE(contains(wrongType.error().message,
                         "(NORMAL of meshes[0].primitives[0]): SCALAR unsigned short is not "
                         "allowed, expected VEC3 float"))
        << wrongType.error().message;

    gltf.attributes = R"({"POSITION":0,"TEXCOORD_0":2})";
    gltf.accessors = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
        {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
        {"bufferView":0,"componentType":5126,"count":2,"type":"VEC2"}])";
    Result<Model> wrongCount = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(wrongCount.ok());
    EXPECT_TRUE(contains(wrongCount.error().message, "differs from the POSITION count 3"))
        << wrongCount.error().message;
}

TEST(GltfHostile, StripsAndFansBecomeTriangleLists) {
    TempDir dir;
    std::vector<uint8_t> bin;
    test::appendValues<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    TriangleGltf gltf;
    gltf.byteLength = bin.size();
    gltf.indices.clear();
    gltf.accessors = R"([{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"}])";
    gltf.bufferViews = R"([{"buffer":0,"byteLength":48}])";
    test::writeBytes(dir.file("triangle.bin"), bin);
    const std::pair<int, std::vector<uint32_t>> cases[] = {{5, {0, 1, 2, 1, 3, 2}}, {6, {1, 2, 0, 2, 3, 0}}};
    for (const auto& [mode, expected] : cases) {
        gltf.mode = ",\"mode\":" + std::to_string(mode);
        test::writeText(dir.file("model.gltf"), gltf.json());
        Result<Model> model = loadGltf(dir.file("model.gltf"));
        ASSERT_TRUE(model.ok()) << model.error().message;
        EXPECT_EQ(model->meshes[0].primitives.at(0).mesh.indices, expected) << "mode " << mode;
    }
    gltf.mode = ",\"mode\":1";
    test::writeText(dir.file("model.gltf"), gltf.json());
    Result<Model> lines = loadGltf(dir.file("model.gltf"));
    ASSERT_TRUE(lines.ok()) << lines.error().message;
    EXPECT_TRUE(lines->meshes[0].primitives.empty());
    EXPECT_TRUE(anyWarningContains(*lines, "mode LINES (1) is not supported"));
}

TEST(GltfHostile, NodeMatrices) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.nodes = R"([{"mesh":0,"matrix":[2,0,0,0, 0,3,0,0, 0,0,-4,0, 5,6,7,1]}])";
    Result<Model> mirrored = loadTriangle(dir.path(), gltf);
    ASSERT_TRUE(mirrored.ok()) << mirrored.error().message;
    const ModelNode& node = mirrored->nodes.at(0);
    EXPECT_EQ(node.translation, glm::vec3(5, 6, 7));
    const glm::mat3 rebuilt = glm::mat3_cast(node.rotation) * glm::mat3(glm::scale(glm::mat4(1.0f), node.scale));
    EXPECT_NEAR(glm::length(rebuilt[0] - glm::vec3(2, 0, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(rebuilt[1] - glm::vec3(0, 3, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(rebuilt[2] - glm::vec3(0, 0, -4)), 0.0f, 1e-5f);

    gltf.nodes = R"([{"mesh":0,"matrix":[1,0,0,0, 1,1,0,0, 0,0,1,0, 0,0,0,1]}])"; // shear
    Result<Model> sheared = loadTriangle(dir.path(), gltf);
    ASSERT_TRUE(sheared.ok()) << sheared.error().message;
    EXPECT_TRUE(anyWarningContains(*sheared, "identity is used"));
    EXPECT_EQ(sheared->nodes.at(0).scale, glm::vec3(1.0f));
}

TEST(GltfHostile, DanglingReferencesAreErrors) {
    const std::pair<std::string, std::string> cases[] = {
        {R"({"POSITION":9})", "accessors[9], which does not exist"},
        {R"({"POSITION":0},"material":3)", "material 3 does not exist"},
    };
    for (const auto& [attributes, expected] : cases) {
        TempDir dir;
        TriangleGltf gltf;
        gltf.attributes = attributes;
        Result<Model> model = loadTriangle(dir.path(), gltf);
        ASSERT_FALSE(model.ok()) << attributes;
        EXPECT_TRUE(contains(model.error().message, expected)) << model.error().message;
    }
    TempDir dir;
    TriangleGltf gltf;
    gltf.nodes = R"([{"mesh":4}])";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "nodes[0].mesh = 4 does not exist")) << model.error().message;
}

} // namespace
} // namespace penumbra
