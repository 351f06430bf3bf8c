// SPDX-License-Identifier: MIT
// asset.version and asset.minVersion: only glTF 2.x loads, with a message naming file and version.
#include "assets/TriangleGltf.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::loadTriangle;
using test::TempDir;
using test::TriangleGltf;

// The Debian package assimp-testmodels' glTF 1.0 samples.
const fs::path kAssimpGltf1Dir = "/usr/share/assimp/models/glTF";

Result<Model> loadWithAsset(const TempDir& dir, const std::string& asset) {
    TriangleGltf gltf;
    gltf.asset = asset;
    return loadTriangle(dir.path(), gltf);
}

struct Refusal {
    const char* asset;
    const char* message; // the whole error message
};

TEST(GltfVersion, OtherMajorVersionsAndBadVersionsAreRefused) {
    const Refusal cases[] = {
        {R"({"version":"1.0"})", R"(model.gltf: asset.version "1.0": glTF 1.0 is not supported; only glTF 2.x is supported)"},
        {R"({"version":"3.0","generator":"x"})",
         R"(model.gltf: asset.version "3.0": glTF 3.0 is not supported; only glTF 2.x is supported)"},
        {R"({"version":"0.8"})", R"(model.gltf: asset.version "0.8": glTF 0.8 is not supported; only glTF 2.x is supported)"},
        {R"({"version":1})", R"(model.gltf: asset.version is the number 1, not a string such as "2.0"; only glTF 2.x is supported)"},
        {R"({"version":2.0})",
         R"(model.gltf: asset.version is the number 2.0, not a string such as "2.0"; only glTF 2.x is supported)"},
        {R"({"version":1.000000000000000000000000000000000000000000000001})",
         R"(model.gltf: asset.version is the number 1.00000000000000000000000000000000000000..., not a string such as "2.0"; only glTF 2.x is supported)"},
        {R"({"version":{"major":2}})",
         R"(model.gltf: asset.version is an object, not a string such as "2.0"; only glTF 2.x is supported)"},
        {R"({"version":null})", R"(model.gltf: asset.version is null, not a string such as "2.0"; only glTF 2.x is supported)"},
        {R"({"version":"2"})",
         R"(model.gltf: asset.version "2" is not a glTF version (MAJOR.MINOR); only glTF 2.x is supported)"},
        {R"({"version":"2.0.1"})",
         R"(model.gltf: asset.version "2.0.1" is not a glTF version (MAJOR.MINOR); only glTF 2.x is supported)"},
        {R"({"version":"v2.0"})",
         R"(model.gltf: asset.version "v2.0" is not a glTF version (MAJOR.MINOR); only glTF 2.x is supported)"},
        {R"({"version":"99999999999.0"})",
         R"(model.gltf: asset.version "99999999999.0" is not a glTF version (MAJOR.MINOR); only glTF 2.x is supported)"},
        {R"({"version":"\u0001\u00e9xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"})",
         R"(model.gltf: asset.version "???xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx..." is not a glTF version (MAJOR.MINOR); only glTF 2.x is supported)"},
        {R"({"generator":"no version"})", "model.gltf: asset.version is missing; only glTF 2.x is supported"},
        {R"({"version":"2.0","minVersion":"2.1"})",
         R"(model.gltf: asset.minVersion "2.1": the file needs glTF 2.1 or newer; this loader supports glTF 2.0)"},
        {R"({"minVersion":"3.0","version":"2.0"})",
         R"(model.gltf: asset.minVersion "3.0": the file needs glTF 3.0 or newer; this loader supports glTF 2.0)"},
        {R"({"version":"2.0","minVersion":2})",
         R"(model.gltf: asset.minVersion is the number 2, not a string such as "2.0")"},
        {R"({"version":"2.0","minVersion":"latest"})",
         R"(model.gltf: asset.minVersion "latest" is not a glTF version (MAJOR.MINOR))"},
    };
    TempDir dir;
    for (const Refusal& c : cases) {
        Result<Model> model = loadWithAsset(dir, c.asset);
        ASSERT_FALSE(model.ok()) << c.asset;
        EXPECT_EQ(model.error().message, c.message) << c.asset;
    }
}

TEST(GltfVersion, Version2xLoads) {
    // A newer minor version stays readable (glTF 2.0, "asset"); a nested "version" is not the asset's.
    const char* accepted[] = {
        R"({"version":"2.0"})",
        R"({"version":"2.1"})",
        R"({"version":"2.0","minVersion":"2.0"})",
        R"({"version":"2.0","minVersion":"1.0"})",
        R"({"profile":{"version":"1.0.2"},"extras":{"version":1},"version":"2.0","copyright":"x"})",
    };
    TempDir dir;
    for (const char* asset : accepted) {
        Result<Model> model = loadWithAsset(dir, asset);
        ASSERT_TRUE(model.ok()) << asset << ": " << model.error().message;
        EXPECT_EQ(model->meshes.size(), 1u) << asset;
    }
}

TEST(GltfVersion, GlbWithAGltf1JsonChunkIsRefused) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferUri.clear();
    gltf.asset = R"({"version":"1.0"})";
    test::writeBytes(dir.file("old.glb"), test::makeGlb(gltf.json(), test::triangleBin()));
    Result<Model> model = loadGltf(dir.file("old.glb"));
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(model.error().message,
              R"(old.glb: asset.version "1.0": glTF 1.0 is not supported; only glTF 2.x is supported)");
}

TEST(GltfVersion, SyntaxErrorsAndAMissingAssetAreLeftToTheParser) {
    TempDir dir;
    test::writeText(dir.file("broken.gltf"), R"({"asset":{"version":"2.0"},"scenes":[)");
    Result<Model> broken = loadGltf(dir.file("broken.gltf"));
    ASSERT_FALSE(broken.ok());
    EXPECT_FALSE(contains(broken.error().message, "asset.version")) << broken.error().message;
    test::writeText(dir.file("early.gltf"), R"({"asset":{"version":"1.0",)");
    Result<Model> early = loadGltf(dir.file("early.gltf"));
    ASSERT_FALSE(early.ok());
    EXPECT_FALSE(contains(early.error().message, "asset.version")) << early.error().message;
    test::writeText(dir.file("none.gltf"), R"({"scenes":[]})");
    Result<Model> none = loadGltf(dir.file("none.gltf"));
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(contains(none.error().message, "none.gltf: \"asset\"")) << none.error().message;
}

// Every glTF 1.0 sample of assimp-testmodels is refused, naming the file and its version.
TEST(GltfVersion, AssimpGltf1ModelsAreRefused) {
    if (!fs::is_directory(kAssimpGltf1Dir)) GTEST_SKIP() << kAssimpGltf1Dir << " missing (package assimp-testmodels)";
    size_t tried = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kAssimpGltf1Dir)) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".gltf" && extension != ".glb")) continue;
        ++tried;
        const std::string name = entry.path().filename().string();
        Result<Model> model = loadGltf(entry.path().string());
        ASSERT_FALSE(model.ok()) << entry.path() << " loaded";
        const std::string& message = model.error().message;
        if (extension == ".glb") {
            // KHR_binary_glTF: the container itself says version 1.
            EXPECT_TRUE(contains(message, name + ": GLB version 1 is not 2")) << message;
        } else {
            EXPECT_EQ(message.rfind(name + ": asset.version ", 0), 0u) << message;
            EXPECT_TRUE(contains(message, "glTF 1.0 is not supported") || contains(message, "is the number 1,"))
                << message;
            EXPECT_TRUE(contains(message, "only glTF 2.x is supported")) << message;
        }
    }
    std::printf("[gltf-version] %zu glTF 1.0 files of %s refused\n", tried, kAssimpGltf1Dir.c_str());
    EXPECT_GT(tried, 0u);
}

} // namespace
} // namespace penumbra
