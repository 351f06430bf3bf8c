// SPDX-License-Identifier: MIT
#include "../../src/assets/GltfLoader.h"

#include "assets/GltfTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using test::anyWarningContains;
using test::contains;
using test::kAssimpGltfDir;

#define SKIP_WITHOUT_ASSIMP_MODELS()                                                                              \
    if (!fs::is_directory(kAssimpGltfDir)) GTEST_SKIP() << kAssimpGltfDir << " missing (package assimp-testmodels)"

Result<Model> loadModel(const std::string& relative) { return loadGltf((kAssimpGltfDir / relative).string()); }

void expectUnitBox(const Model& model) {
    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
    const MeshData& mesh = model.meshes[0].primitives[0].mesh;
    EXPECT_EQ(mesh.vertices.size(), 24u);
    EXPECT_EQ(mesh.indices.size(), 36u);
    EXPECT_EQ(model.materials.size(), 1u);
    ASSERT_EQ(model.nodes.size(), 2u);
    EXPECT_EQ(model.nodes[0].parent, -1);
    EXPECT_EQ(model.nodes[1].parent, 0);
    EXPECT_EQ(model.nodes[1].mesh, 0);
    // The root's matrix turns +Y to -Z (a -90 degree turn about X), decomposed into a rotation.
    const glm::vec3 turned = model.nodes[0].rotation * glm::vec3(0, 1, 0);
    EXPECT_NEAR(turned.z, -1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(model.nodes[0].scale - glm::vec3(1.0f)), 0.0f, 1e-5f);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(model.boundsMin[axis], -0.5f, 1e-5f);
        EXPECT_NEAR(model.boundsMax[axis], 0.5f, 1e-5f);
    }
    EXPECT_EQ(test::modelProblem(model), "");
}

void expectCesiumTexture(const Model& model) {
    ASSERT_EQ(model.textures.size(), 1u);
    EXPECT_TRUE(model.textures[0].srgb);
    EXPECT_GT(model.textures[0].image.width, 0u);
    EXPECT_GT(model.textures[0].image.height, 0u);
    EXPECT_EQ(model.materials[0].baseColorTexture, 0);
    EXPECT_FLOAT_EQ(model.materials[0].metallicFactor, 0.0f);
}

TEST(GltfLoader, BoxTexturedSeparateFiles) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxTextured-glTF/BoxTextured.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    expectUnitBox(*model);
    expectCesiumTexture(*model);
    EXPECT_TRUE(model->warnings.empty()) << test::joined(model->warnings);
}

TEST(GltfLoader, BoxTexturedBinary) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxTextured-glTF-Binary/BoxTextured.glb");
    ASSERT_TRUE(model.ok()) << model.error().message;
    expectUnitBox(*model);
    expectCesiumTexture(*model); // the PNG sits in a bufferView of the BIN chunk
    EXPECT_TRUE(model->warnings.empty()) << test::joined(model->warnings);
}

TEST(GltfLoader, BoxTexturedEmbedded) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxTextured-glTF-Embedded/BoxTextured.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    expectUnitBox(*model);
    expectCesiumTexture(*model); // buffer and image as data: URIs
    EXPECT_TRUE(model->warnings.empty()) << test::joined(model->warnings);
}

TEST(GltfLoader, BoxTexturedSpecularGlossinessUsesItsFallback) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    expectUnitBox(*model);
    expectCesiumTexture(*model);
    EXPECT_TRUE(anyWarningContains(*model, "KHR_materials_pbrSpecularGlossiness"))
        << test::joined(model->warnings);
}

TEST(GltfLoader, BoxTexturedTechniqueWebGlLoadsWithDefaultMaterial) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    expectUnitBox(*model);
    EXPECT_TRUE(anyWarningContains(*model, "KHR_technique_webgl")) << test::joined(model->warnings);
    EXPECT_EQ(model->materials[0].baseColorTexture, -1);
}

TEST(GltfLoader, TwoCylinderEngineBinary) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    const auto start = std::chrono::steady_clock::now();
    Result<Model> model = loadModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(model.ok()) << model.error().message;
    std::printf("2CylinderEngine.glb loaded in %.1f ms\n", ms);
    EXPECT_EQ(model->meshes.size(), 29u);
    size_t primitives = 0;
    for (const ModelMesh& mesh : model->meshes) primitives += mesh.primitives.size();
    EXPECT_EQ(primitives, 34u);
    EXPECT_EQ(test::vertexCount(*model), 55843u);
    EXPECT_EQ(test::indexCount(*model), 227190u);
    EXPECT_EQ(model->materials.size(), 34u);
    EXPECT_TRUE(model->textures.empty());
    EXPECT_EQ(model->nodes.size(), 82u);
    const glm::vec3 expectedMin(-373.2935f, -188.2828f, -140.0f);
    const glm::vec3 expectedMax(371.6922f, 115.2585f, 135.2584f);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(model->boundsMin[axis], expectedMin[axis], 0.5f);
        EXPECT_NEAR(model->boundsMax[axis], expectedMax[axis], 0.5f);
    }
    EXPECT_EQ(test::modelProblem(*model), "");
    EXPECT_TRUE(model->warnings.empty()) << test::joined(model->warnings);
}

TEST(GltfLoader, ClearCoat) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("ClearCoat-glTF/ClearCoatTest.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_EQ(model->meshes.size(), 27u);
    EXPECT_EQ(test::vertexCount(*model), 20106u);
    EXPECT_EQ(test::indexCount(*model), 111348u);
    EXPECT_EQ(model->materials.size(), 19u);
    EXPECT_EQ(model->nodes.size(), 33u);
    // Core slots only (the ignored clearcoat extension's textures are not loaded): five
    // (image, colour space) pairs, among them a JPEG normal map, sampled linear.
    ASSERT_EQ(model->textures.size(), 5u);
    auto jpeg = std::find_if(model->textures.begin(), model->textures.end(),
                             [](const ModelTexture& t) { return t.name == "PlasticWrap_normals"; });
    ASSERT_NE(jpeg, model->textures.end());
    EXPECT_FALSE(jpeg->srgb);
    EXPECT_GT(jpeg->image.width, 0u);
    const glm::vec3 expectedMin(-7.3578f, -6.25f, -0.06f);
    const glm::vec3 expectedMax(3.1f, 6.8545f, 1.05f);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(model->boundsMin[axis], expectedMin[axis], 0.01f);
        EXPECT_NEAR(model->boundsMax[axis], expectedMax[axis], 0.01f);
    }
    EXPECT_TRUE(anyWarningContains(*model, "KHR_materials_clearcoat")) << test::joined(model->warnings);
    EXPECT_EQ(test::modelProblem(*model), "");
}

TEST(GltfLoader, IndexOutOfRangeIsRejected) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    for (const char* file :
         {"IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf"}) {
        Result<Model> model = loadModel(file);
        ASSERT_FALSE(model.ok()) << file;
        EXPECT_TRUE(contains(model.error().message, "indices of meshes[0].primitives[0]"))
            << model.error().message;
        EXPECT_TRUE(contains(model.error().message, ">= vertex count")) << model.error().message;
    }
}

TEST(GltfLoader, BoxWithInfinitesDropsTheBadTriangles) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_TRUE(anyWarningContains(*model, "non-finite POSITION")) << test::joined(model->warnings);
    EXPECT_EQ(test::modelProblem(*model), "");
}

TEST(GltfLoader, BoxBadNormalsAreRepaired) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("BoxBadNormals-glTF-Binary/BoxBadNormals.glb");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_TRUE(anyWarningContains(*model, "NORMAL")) << test::joined(model->warnings);
    ASSERT_EQ(model->meshes.size(), 1u);
    EXPECT_EQ(model->meshes[0].primitives.at(0).mesh.vertices.size(), 24u);
    EXPECT_EQ(test::modelProblem(*model), "");
}

TEST(GltfLoader, RecursiveNodesAreRejected) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("RecursiveNodes/RecursiveNodes.gltf");
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "cycle")) << model.error().message;
}

TEST(GltfLoader, MissingBinNamesTheFile) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("MissingBin/BoxTextured.gltf");
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "BoxTextured.gltf:")) << model.error().message;
    EXPECT_TRUE(contains(model.error().message, "BoxTextured0.bin")) << model.error().message;
}

TEST(GltfLoader, DracoIsAnUnsupportedRequiredExtension) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("draco/2CylinderEngine.gltf");
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "KHR_draco_mesh_compression")) << model.error().message;
}

TEST(GltfLoader, ModelsWithoutScenesOrNodesLoadEmpty) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    for (const char* file : {"TestNoRootNode/NoScene.gltf", "TestNoRootNode/SceneWithoutNodes.gltf"}) {
        Result<Model> model = loadModel(file);
        ASSERT_TRUE(model.ok()) << model.error().message;
        EXPECT_TRUE(model->nodes.empty()) << file;
        EXPECT_EQ(model->boundsMin, glm::vec3(0.0f));
        EXPECT_EQ(model->boundsMax, glm::vec3(0.0f));
    }
}

TEST(GltfLoader, PrimitiveModes) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    const fs::path folder = kAssimpGltfDir / "glTF-Asset-Generator/Mesh_PrimitiveMode";
    for (int i = 0; i <= 15; ++i) {
        const std::string name =
            "Mesh_PrimitiveMode_" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".gltf";
        Result<Model> model = loadGltf((folder / name).string());
        ASSERT_TRUE(model.ok()) << model.error().message;
        EXPECT_EQ(test::modelProblem(*model), "") << name;
        size_t primitives = 0;
        for (const ModelMesh& mesh : model->meshes) primitives += mesh.primitives.size();
        // Points and lines are skipped with a warning; triangles, strips and fans all load.
        EXPECT_TRUE(primitives == 1 || anyWarningContains(*model, "is not supported")) << name;
    }
}

TEST(GltfLoader, IncorrectVertexArraysKeepWholeTriangles) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    Result<Model> model = loadModel("IncorrectVertexArrays/Cube.gltf");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_TRUE(anyWarningContains(*model, "not a multiple of 3")) << test::joined(model->warnings);
    EXPECT_EQ(test::modelProblem(*model), "");
}

// Every glTF under the assimp tree: no crash, no NaN, and either a model or a message.
TEST(GltfLoaderCorpus, EveryAssimpModelLoadsOrFailsCleanly) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kAssimpGltfDir)) {
        const std::string extension = entry.path().extension().string();
        if (entry.is_regular_file() && (extension == ".gltf" || extension == ".glb")) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());
    size_t loaded = 0;
    size_t withWarnings = 0;
    size_t failed = 0;
    for (const fs::path& file : files) {
        const std::string relative = file.lexically_relative(kAssimpGltfDir).string();
        Result<Model> model = loadGltf(file.string());
        if (!model.ok()) {
            ++failed;
            EXPECT_FALSE(model.error().message.empty()) << relative;
            std::printf("  ERROR  %s\n         %s\n", relative.c_str(), model.error().message.c_str());
            continue;
        }
        ++loaded;
        withWarnings += model->warnings.empty() ? 0 : 1;
        EXPECT_EQ(test::modelProblem(*model), "") << relative;
        std::printf("  %s %s (%zu meshes, %zu vertices, %zu textures)\n",
                    model->warnings.empty() ? "OK    " : "WARN  ", relative.c_str(), model->meshes.size(),
                    test::vertexCount(*model), model->textures.size());
        for (const std::string& warning : model->warnings) std::printf("         %s\n", warning.c_str());
    }
    std::printf("%zu files: %zu loaded (%zu with warnings), %zu failed with an error\n", files.size(), loaded,
                withWarnings, failed);
}

} // namespace
} // namespace penumbra
