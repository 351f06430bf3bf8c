// SPDX-License-Identifier: MIT
// Hostile files and containers: URIs, file types, GLB framing, caps, images.
#include "assets/TriangleGltf.h"
#include "support/DeadlineChild.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using test::anyWarningContains;
using test::contains;
using test::loadTriangle;
using test::TempDir;
using test::triangleBin;
using test::TriangleGltf;

TEST(GltfHostile, ValidTriangleLoads) {
    TempDir dir;
    Result<Model> model = loadTriangle(dir.path(), {});
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->meshes.at(0).primitives.size(), 1u);
    const MeshData& mesh = model->meshes[0].primitives[0].mesh;
    EXPECT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_NEAR(mesh.vertices[0].normal.z, 1.0f, 1e-6f); // generated: counter-clockwise faces +Z
    EXPECT_EQ(test::modelProblem(*model), "");
    EXPECT_TRUE(model->warnings.empty()) << test::joined(model->warnings);
}

TEST(GltfHostile, UriOutsideTheModelFolderIsRefused) {
    TempDir dir;
    test::writeBytes(dir.file("outside.bin"), triangleBin());
    TriangleGltf gltf;
    gltf.bufferUri = "../outside.bin";
    Result<Model> model = loadTriangle(dir.path() / "model", gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "outside the model folder")) << model.error().message;
    EXPECT_TRUE(contains(model.error().message, "model.gltf:")) << model.error().message;

    GltfLoadOptions options;
    options.allowOutsideFolder = true;
    Result<Model> allowed = loadGltf(dir.file("model/model.gltf"), options);
    EXPECT_TRUE(allowed.ok()) << allowed.error().message;
}

TEST(GltfHostile, SymlinkLeadingOutsideIsRefused) {
    TempDir dir;
    test::writeBytes(dir.file("secret.bin"), triangleBin());
    fs::create_directories(dir.path() / "model");
    fs::create_symlink(dir.path() / "secret.bin", dir.path() / "model" / "link.bin");
    TriangleGltf gltf;
    gltf.bufferUri = "link.bin";
    Result<Model> model = loadTriangle(dir.path() / "model", gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "outside the model folder")) << model.error().message;
}

TEST(GltfHostile, UriNamingADirectoryIsRefused) {
    for (const char* uri : {"sub", ".", "%2E", "sub/..", ""}) {
        TempDir dir;
        fs::create_directories(dir.path() / "sub");
        TriangleGltf gltf;
        gltf.bufferUri = uri;
        Result<Model> model = loadTriangle(dir.path(), gltf);
        ASSERT_FALSE(model.ok()) << uri;
        EXPECT_FALSE(model.error().message.empty());
        if (std::string(uri) == "sub") {
            EXPECT_TRUE(contains(model.error().message, "is a directory")) << model.error().message;
        }
    }
}

TEST(GltfHostile, UriNamingAFifoOrDeviceIsRefusedWithoutBlocking) {
    TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("pipe.bin").c_str(), 0600), 0);
    TriangleGltf gltf;
    gltf.bufferUri = "pipe.bin";
    Result<Model> fifo = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(fifo.ok());
    EXPECT_TRUE(contains(fifo.error().message, "FIFO")) << fifo.error().message;

    GltfLoadOptions options;
    options.allowOutsideFolder = true;
    gltf.bufferUri = "/../../../../../../../../dev/zero";
    Result<Model> device = loadTriangle(dir.path(), gltf, options);
    ASSERT_FALSE(device.ok());
    EXPECT_TRUE(contains(device.error().message, "device")) << device.error().message;
}

TEST(GltfHostile, AbsoluteAndSchemeUrisStayInsideTheFolder) {
    for (const char* uri : {"/etc/passwd", "file:///etc/passwd", "http://example.com/a.bin"}) {
        TempDir dir;
        TriangleGltf gltf;
        gltf.bufferUri = uri;
        Result<Model> model = loadTriangle(dir.path(), gltf);
        ASSERT_FALSE(model.ok()) << uri;
        EXPECT_TRUE(contains(model.error().message, "not found")) << model.error().message;
    }
}

TEST(GltfHostile, ModelPathThatIsNotARegularFile) {
    TempDir dir;
    Result<Model> directory = loadGltf(dir.path().string());
    ASSERT_FALSE(directory.ok());
    EXPECT_TRUE(contains(directory.error().message, "directory")) << directory.error().message;
    EXPECT_FALSE(loadGltf(dir.file("missing.gltf")).ok());
    test::writeText(dir.file("empty.gltf"), "");
    EXPECT_FALSE(loadGltf(dir.file("empty.gltf")).ok());
    test::writeText(dir.file("garbage.gltf"), "{\"asset\": [1, 2,");
    Result<Model> garbage = loadGltf(dir.file("garbage.gltf"));
    ASSERT_FALSE(garbage.ok());
    EXPECT_TRUE(contains(garbage.error().message, "garbage.gltf:")) << garbage.error().message;
}

TEST(GltfHostile, GlbWithEmptyBinChunk) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferUri.clear();
    test::writeBytes(dir.file("empty-bin.glb"), test::makeGlb(gltf.json(), {}, true));
    Result<Model> model = loadGltf(dir.file("empty-bin.glb"));
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "BIN chunk is empty")) << model.error().message;
}

TEST(GltfHostile, GlbBufferOfLengthZero) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferUri.clear();
    gltf.byteLength = 0; // tinygltf 2.7.0 throws std::out_of_range from vector::at(0) here
    test::writeBytes(dir.file("zero.glb"), test::makeGlb(gltf.json(), triangleBin()));
    Result<Model> model = loadGltf(dir.file("zero.glb"));
    ASSERT_FALSE(model.ok());
    EXPECT_FALSE(model.error().message.empty());
}

TEST(GltfHostile, EveryTruncationOfAGlbFailsCleanly) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferUri.clear();
    const std::vector<uint8_t> glb = test::makeGlb(gltf.json(), triangleBin());
    test::writeBytes(dir.file("whole.glb"), glb);
    ASSERT_TRUE(loadGltf(dir.file("whole.glb")).ok());
    for (size_t length = 0; length < glb.size(); ++length) {
        test::writeBytes(dir.file("cut.glb"), std::vector<uint8_t>(glb.begin(), glb.begin() + long(length)));
        Result<Model> model = loadGltf(dir.file("cut.glb"));
        ASSERT_FALSE(model.ok()) << length;
        EXPECT_FALSE(model.error().message.empty());
        if (length >= 20) {
            EXPECT_TRUE(contains(model.error().message, "truncated GLB")) << model.error().message;
        }
    }
}

TEST(GltfHostile, ImageBufferViewOutOfRangeIsRejectedBeforeDecoding) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.bufferUri.clear();
    gltf.bufferViews = R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6},
                          {"buffer":0,"byteOffset":40,"byteLength":100000}])";
    gltf.extra = R"("images":[{"bufferView":2,"mimeType":"image/png"}],)";
    test::writeBytes(dir.file("image.glb"), test::makeGlb(gltf.json(), triangleBin()));
    Result<Model> model = loadGltf(dir.file("image.glb"));
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(
        contains(model.error().message, "images[0]: bufferViews[2] byte range 40..100040 exceeds buffers[0]"))
        << model.error().message;
}

TEST(GltfHostile, DeeplyNestedJsonIsRejected) {
    TempDir dir;
    TriangleGltf gltf;
    gltf.extra = R"("extras":)" + std::string(100000, '[') + std::string(100000, ']') + ",";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "nested deeper")) << model.error().message;
}

TEST(GltfHostile, LoadBudget) {
    TempDir dir;
    GltfLoadOptions options;
    options.maxTotalBytes = 100; // the JSON alone is larger
    Result<Model> model = loadTriangle(dir.path(), {}, options);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error().message, "maxTotalBytes")) << model.error().message;
    options = {};
    options.maxFileBytes = 40; // triangle.bin has 44 bytes
    options.maxTotalBytes = uint64_t(1) << 20;
    test::writeText(dir.file("tiny.gltf"), "{}");
    EXPECT_FALSE(loadTriangle(dir.path(), {}, options).ok());
}

TEST(GltfHostile, UndecodableImagesAreLeftOutWithAWarning) {
    TempDir dir;
    test::writeText(dir.file("fake.png"), "this is not a PNG");
    TriangleGltf gltf;
    // The second image is the CVE-2022-3008 payload: it must not run anything.
    gltf.extra =
        R"("images":[{"uri":"fake.png"},{"uri":"a`touch pwned`.png"}],"textures":[{"source":0},{"source":1}],
        "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}},"emissiveTexture":{"index":1}}],)";
    gltf.attributes = R"({"POSITION":0},"material":0)";
    Result<Model> model = loadTriangle(dir.path(), gltf);
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_TRUE(model->textures.empty());
    EXPECT_EQ(model->materials.at(0).baseColorTexture, -1);
    EXPECT_TRUE(anyWarningContains(*model, "unrecognised format")) << test::joined(model->warnings);
    EXPECT_FALSE(fs::exists(dir.path() / "pwned"));
    EXPECT_FALSE(fs::exists("pwned"));
}

// A Radiance HDR texture whose RLE run count of 0 hangs stb_image 2.27 (CVE-2021-42715): refused by
// the signature allow-list before decoding, so the model loads without it, within the deadline.
TEST(GltfHostile, RadianceHdrTextureIsLeftOutWithoutDecoding) {
    TempDir dir;
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    std::vector<uint8_t> hdr(header.begin(), header.end());
    hdr.insert(hdr.end(), {2, 2, 0, 8, 0});
    test::writeBytes(dir.file("sky.hdr"), hdr);
    TriangleGltf gltf;
    gltf.extra = R"("images":[{"uri":"sky.hdr"}],"textures":[{"source":0}],
        "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)";
    gltf.attributes = R"({"POSITION":0},"material":0)";
    const test::ChildResult r = test::runWithDeadline(
        [&] {
            Result<Model> model = loadTriangle(dir.path(), gltf);
            if (!model) return "error: " + model.error().message;
            return std::to_string(model->textures.size()) + " textures; " + test::joined(model->warnings);
        },
        10);
    ASSERT_TRUE(r.finished) << "the loader hung or crashed (signal " << r.signal << ")";
    EXPECT_TRUE(contains(r.output, "0 textures; ")) << r.output;
    EXPECT_TRUE(contains(r.output, "model.gltf: image 'images[0] (sky.hdr)': unrecognised format")) << r.output;
}

} // namespace
} // namespace penumbra
