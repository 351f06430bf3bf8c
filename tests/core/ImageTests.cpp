// SPDX-License-Identifier: MIT
#include "penumbra/core/Image.h"
#include "support/DeadlineChild.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

class ImageFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        mDir = fs::temp_directory_path() /
               ("penumbra-image-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(mDir);
        fs::create_directories(mDir);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(mDir, ec);
    }

    std::string path(const std::string& name) const { return (mDir / name).string(); }

    void writeBytes(const std::string& name, const std::vector<uint8_t>& bytes) const {
        std::ofstream out(path(name), std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }

    static std::vector<uint8_t> readBytes(const std::string& file) {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    fs::path mDir;
};

Image8 makeGradient(uint32_t width, uint32_t height) {
    Image8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = image.pixel(x, y);
            p[0] = uint8_t(x * 17);
            p[1] = uint8_t(y * 29);
            p[2] = uint8_t((x + y) * 7);
            p[3] = uint8_t(255 - x);
        }
    }
    return image;
}

uint32_t crc32(const uint8_t* data, size_t size) {
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void appendBigEndian(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(value >> shift));
}

void appendChunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& payload) {
    appendBigEndian(out, uint32_t(payload.size()));
    size_t typeStart = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), payload.begin(), payload.end());
    appendBigEndian(out, crc32(out.data() + typeStart, out.size() - typeStart));
}

// A well-formed PNG signature, IHDR (8-bit RGBA) and IEND with no pixel data.
std::vector<uint8_t> pngHeaderOnly(uint32_t width, uint32_t height) {
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<uint8_t> ihdr;
    appendBigEndian(ihdr, width);
    appendBigEndian(ihdr, height);
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});
    appendChunk(png, "IHDR", ihdr);
    appendChunk(png, "IEND", {});
    return png;
}

// 2x2 24-bit BMP, bottom-up rows: red, green / blue, white.
std::vector<uint8_t> tinyBmp() {
    std::vector<uint8_t> bmp = {'B', 'M'};
    auto le32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) bmp.push_back(uint8_t(v >> (8 * i)));
    };
    auto le16 = [&](uint16_t v) {
        bmp.push_back(uint8_t(v));
        bmp.push_back(uint8_t(v >> 8));
    };
    const uint32_t rowBytes = 8; // 2 pixels * 3 bytes, padded to 4
    le32(14 + 40 + rowBytes * 2);
    le32(0);
    le32(14 + 40);
    le32(40);
    le32(2);
    le32(2);
    le16(1);
    le16(24);
    le32(0);
    le32(rowBytes * 2);
    le32(2835);
    le32(2835);
    le32(0);
    le32(0);
    // Bottom row first, BGR: blue, white.
    bmp.insert(bmp.end(), {255, 0, 0, 255, 255, 255, 0, 0});
    // Top row: red, green.
    bmp.insert(bmp.end(), {0, 0, 255, 0, 255, 0, 0, 0});
    return bmp;
}

// SOI, then a baseline SOF0 frame header for a 3-component image; no scan data.
std::vector<uint8_t> jpegHeaderOnly(uint16_t width, uint16_t height) {
    std::vector<uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0, 1, 1, 0, 0, 1, 0, 1, 0, 0};
    jpeg.insert(jpeg.end(), {0xFF, 0xC0, 0x00, 0x11, 8, uint8_t(height >> 8), uint8_t(height), uint8_t(width >> 8),
                             uint8_t(width), 3, 1, 0x11, 0, 2, 0x11, 1, 3, 0x11, 1});
    jpeg.insert(jpeg.end(), {0xFF, 0xD9});
    return jpeg;
}

void appendToVector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

TEST(ImageTest, PixelAccessorsAddressRowMajorRgba) {
    Image8 image{3, 2, std::vector<uint8_t>(24, 0)};
    image.pixel(2, 1)[1] = 42;
    EXPECT_EQ(image.rgba[(1 * 3 + 2) * 4 + 1], 42);

    ImageF floats{2, 2, std::vector<float>(16, 0.0f)};
    floats.set(1, 0, {0.25f, 0.5f, 0.75f, 1.0f});
    EXPECT_EQ(floats.at(1, 0), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(floats.rgba[4 + 2], 0.75f);
    EXPECT_EQ(floats.at(0, 1), glm::vec4(0.0f));
}

TEST_F(ImageFileTest, PngRoundTripIsLosslessAndLeavesNoTempFiles) {
    Image8 image = makeGradient(13, 7);
    std::string file = path("nested/deeper/out.png");
    Status written = writePng(file, image);
    ASSERT_TRUE(written.ok()) << written.error().message;

    int entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(mDir / "nested/deeper")) ++entries;
    EXPECT_EQ(entries, 1);

    Result<Image8> read = readImage8(file);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->width, 13u);
    EXPECT_EQ(read->height, 7u);
    EXPECT_EQ(read->rgba, image.rgba);
}

TEST_F(ImageFileTest, WritePngOverwritesExistingFile) {
    std::string file = path("same.png");
    ASSERT_TRUE(writePng(file, makeGradient(4, 4)).ok());
    Image8 second = makeGradient(5, 3);
    ASSERT_TRUE(writePng(file, second).ok());
    Result<Image8> read = readImage8(file);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->rgba, second.rgba);
}

TEST_F(ImageFileTest, DecodeFromMemoryMatchesFile) {
    Image8 image = makeGradient(6, 5);
    std::string file = path("mem.png");
    ASSERT_TRUE(writePng(file, image).ok());
    std::vector<uint8_t> bytes = readBytes(file);
    Result<Image8> decoded = decodeImage8(bytes.data(), bytes.size(), "buffer 0");
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    EXPECT_EQ(decoded->rgba, image.rgba);
}

TEST_F(ImageFileTest, BmpIsDecodedTopRowFirstWithOpaqueAlpha) {
    writeBytes("tiny.bmp", tinyBmp());
    Result<Image8> read = readImage8(path("tiny.bmp"));
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(read->width, 2u);
    ASSERT_EQ(read->height, 2u);
    const std::array<std::array<uint8_t, 4>, 4> expected = {{
        {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}}};
    for (uint32_t i = 0; i < 4; ++i) {
        const uint8_t* p = read->pixel(i % 2, i / 2);
        EXPECT_EQ((std::array<uint8_t, 4>{p[0], p[1], p[2], p[3]}), expected[i]) << "pixel " << i;
    }
}

TEST_F(ImageFileTest, WritePngReportsPathAndReasonWhenFolderIsAFile) {
    writeBytes("blocker", {1, 2, 3});
    std::string file = path("blocker/out.png");
    Status written = writePng(file, makeGradient(2, 2));
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find(file), std::string::npos) << written.error().message;
    EXPECT_NE(written.error().message.find("cannot create folder"), std::string::npos) << written.error().message;
}

TEST_F(ImageFileTest, WritePngRejectsInconsistentImages) {
    Image8 wrongSize{4, 4, std::vector<uint8_t>(10)};
    Status written = writePng(path("bad.png"), wrongSize);
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find("pixel buffer"), std::string::npos) << written.error().message;
    EXPECT_FALSE(writePng(path("empty.png"), Image8{}).ok());
    EXPECT_FALSE(fs::exists(path("bad.png")));
}

TEST_F(ImageFileTest, TruncatedPngIsAnError) {
    std::string good = path("good.png");
    ASSERT_TRUE(writePng(good, makeGradient(32, 32)).ok());
    std::vector<uint8_t> bytes = readBytes(good);
    ASSERT_GT(bytes.size(), 60u);
    bytes.resize(bytes.size() / 2);
    writeBytes("truncated.png", bytes);
    Result<Image8> read = readImage8(path("truncated.png"));
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("truncated.png"), std::string::npos) << read.error().message;
    EXPECT_NE(read.error().message.find("decode"), std::string::npos) << read.error().message;
}

TEST_F(ImageFileTest, TextFileNamedPngIsRejectedBySignature) {
    std::string text = "this is not an image\n";
    writeBytes("text.png", std::vector<uint8_t>(text.begin(), text.end()));
    Result<Image8> read = readImage8(path("text.png"));
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("text.png"), std::string::npos);
    EXPECT_NE(read.error().message.find("unrecognised format"), std::string::npos) << read.error().message;
}

TEST_F(ImageFileTest, SignaturelessAndUnhandledFormatsAreRejected) {
    // Uncompressed true-colour TGA header (1x1) followed by one BGRA pixel.
    std::vector<uint8_t> tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 32, 8, 1, 2, 3, 4};
    writeBytes("image.tga", tga);
    EXPECT_FALSE(readImage8(path("image.tga")).ok());
    std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n";
    writeBytes("image.hdr", std::vector<uint8_t>(hdr.begin(), hdr.end()));
    EXPECT_FALSE(readImage8(path("image.hdr")).ok());
}

// Radiance HDR whose first scanline is new-style RLE with a run count of 0. stb_image 2.27 (Debian's
// libstb0) never advances on such a count and loops forever at the end of the data
// (CVE-2021-42715); both of its signatures are built.
std::vector<uint8_t> zeroRunHdr(const std::string& signature) {
    const std::string header = signature + "\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    std::vector<uint8_t> bytes(header.begin(), header.end());
    bytes.insert(bytes.end(), {2, 2, 0, 8, 0}); // RLE marker, width 8, then a count of 0
    return bytes;
}

// Radiance HDR is outside the signature allow-list, so the hostile file never reaches stb_image:
// refused at once (the deadline turns a regression into a failure instead of a hung suite).
TEST_F(ImageFileTest, RadianceHdrWithAZeroRunLengthIsRefusedBeforeDecoding) {
    for (const std::string signature : {"#?RADIANCE", "#?RGBE"}) {
        const std::vector<uint8_t> hdr = zeroRunHdr(signature);
        writeBytes("sky.hdr", hdr);
        writeBytes("sky.png", hdr);
        const test::ChildResult r = test::runWithDeadline(
            [&] {
                std::string out;
                for (const Result<Image8>& read : {decodeImage8(hdr.data(), hdr.size(), "memory.hdr"),
                                                    readImage8(path("sky.hdr")), readImage8(path("sky.png"))})
                    out += (read.ok() ? std::string("decoded") : read.error().message) + "\n";
                return out;
            },
            10);
        ASSERT_TRUE(r.finished) << signature << ": the loader hung or crashed (signal " << r.signal << ")";
        const std::string accepted = "': unrecognised format (accepted: PNG, JPEG, BMP by signature)\n";
        EXPECT_EQ(r.output, "image 'memory.hdr" + accepted + "image '" + path("sky.hdr") + accepted + "image '" +
                                path("sky.png") + accepted)
            << signature;
    }
}

TEST_F(ImageFileTest, ZeroByteFileIsAnError) {
    writeBytes("empty.png", {});
    Result<Image8> read = readImage8(path("empty.png"));
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("empty"), std::string::npos) << read.error().message;
    EXPECT_FALSE(decodeImage8(nullptr, 0, "nothing").ok());
}

TEST_F(ImageFileTest, DirectoryIsAnError) {
    fs::create_directories(mDir / "folder.png");
    Result<Image8> read = readImage8(path("folder.png"));
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("directory"), std::string::npos) << read.error().message;
}

TEST_F(ImageFileTest, MissingFileIsAnError) {
    std::string file = path("does-not-exist.png");
    Result<Image8> read = readImage8(file);
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find(file), std::string::npos);
    EXPECT_NE(read.error().message.find("No such file"), std::string::npos) << read.error().message;
}

TEST_F(ImageFileTest, HugeDimensionsAreRejectedBeforeDecoding) {
    writeBytes("huge.png", pngHeaderOnly(100000, 100000));
    Result<Image8> read = readImage8(path("huge.png"));
    ASSERT_FALSE(read.ok());
    // The message comes from the header check, not from a failed decode of the missing IDAT.
    EXPECT_NE(read.error().message.find("PNG dimensions 100000x100000"), std::string::npos) << read.error().message;
}

TEST_F(ImageFileTest, HugeJpegAndBmpHeadersAreRejectedBeforeDecoding) {
    std::vector<uint8_t> jpeg = jpegHeaderOnly(60000, 60000);
    Result<Image8> fromJpeg = decodeImage8(jpeg.data(), jpeg.size(), "huge.jpg");
    ASSERT_FALSE(fromJpeg.ok());
    EXPECT_NE(fromJpeg.error().message.find("JPEG dimensions 60000x60000"), std::string::npos)
        << fromJpeg.error().message;

    std::vector<uint8_t> bmp = tinyBmp();
    bmp[18] = 0x20; // width 0x4E20 = 20000
    bmp[19] = 0x4E;
    Result<Image8> fromBmp = decodeImage8(bmp.data(), bmp.size(), "wide.bmp");
    ASSERT_FALSE(fromBmp.ok());
    EXPECT_NE(fromBmp.error().message.find("BMP dimensions 20000x2"), std::string::npos) << fromBmp.error().message;
}

TEST_F(ImageFileTest, JpegDecodesToApproximatelyTheEncodedColour) {
    std::vector<uint8_t> rgb(16 * 16 * 3);
    for (size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = 200;
        rgb[i + 1] = 120;
        rgb[i + 2] = 40;
    }
    std::vector<uint8_t> jpeg;
    ASSERT_TRUE(stbi_write_jpg_to_func(appendToVector, &jpeg, 16, 16, 3, rgb.data(), 95));
    Result<Image8> decoded = decodeImage8(jpeg.data(), jpeg.size(), "solid.jpg");
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    ASSERT_EQ(decoded->width, 16u);
    const uint8_t* p = decoded->pixel(7, 9);
    EXPECT_NEAR(p[0], 200, 4);
    EXPECT_NEAR(p[1], 120, 4);
    EXPECT_NEAR(p[2], 40, 4);
    EXPECT_EQ(p[3], 255);
}

TEST_F(ImageFileTest, DimensionLimitsApplyPerSide) {
    std::vector<uint8_t> wide = pngHeaderOnly(kMaxImageSide + 1, 1);
    Result<Image8> read = decodeImage8(wide.data(), wide.size(), "wide");
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("dimensions"), std::string::npos) << read.error().message;

    // At the limit the header passes and decoding fails on the missing pixel data instead.
    std::vector<uint8_t> atLimit = pngHeaderOnly(kMaxImageSide, 1);
    Result<Image8> limit = decodeImage8(atLimit.data(), atLimit.size(), "at-limit");
    ASSERT_FALSE(limit.ok());
    EXPECT_EQ(limit.error().message.find("dimensions"), std::string::npos) << limit.error().message;
}

} // namespace
} // namespace penumbra
