// SPDX-License-Identifier: MIT
#include "reference/ExrWriter.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <unistd.h>
#include <filesystem>
#include <fstream>

namespace penumbra {
namespace {

ImageF gradient(uint32_t w, uint32_t h) {
    ImageF image;
    image.width = w;
    image.height = h;
    image.rgba.resize(size_t(w) * h * 4);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = float(i) * 1000.0f; // beyond half's range
    return image;
}

std::filesystem::path scratch(const char* name) {
    return std::filesystem::temp_directory_path() / ("penumbra_exr_" + std::to_string(::getpid())) / name;
}

TEST(ExrWriter, WritesAnOpenExrFileWithTheErrorLayer) {
    const std::filesystem::path path = scratch("sub/dir/image.exr");
    const ImageF image = gradient(8, 4), error = gradient(8, 4);
    const Status written = writeExr(path.string(), image, &error);
    ASSERT_TRUE(written) << written.error().message;
    std::ifstream in(path, std::ios::binary);
    unsigned char magic[4] = {};
    in.read(reinterpret_cast<char*>(magic), 4);
    EXPECT_EQ(magic[0], 0x76);
    EXPECT_EQ(magic[1], 0x2f);
    EXPECT_EQ(magic[2], 0x31);
    EXPECT_EQ(magic[3], 0x01);
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    EXPECT_NE(text.str().find("stderr.Y"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));

    // Read back through OpenEXR itself: every value survives exactly.
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ASSERT_EQ(window.max.x - window.min.x + 1, 8);
    ASSERT_EQ(window.max.y - window.min.y + 1, 4);
    std::vector<float> red(32), errorY(32);
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(red.data()), sizeof(float), 8 * sizeof(float)));
    frame.insert("stderr.Y",
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(errorY.data()), sizeof(float), 8 * sizeof(float)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    for (size_t i = 0; i < 32; ++i) {
        EXPECT_EQ(red[i], image.rgba[4 * i]);
        EXPECT_EQ(errorY[i], error.rgba[4 * i + 3]);
    }
    std::filesystem::remove_all(path.parent_path().parent_path().parent_path());
}

TEST(ExrWriter, ReportsPathAndReason) {
    ImageF empty;
    const Status noPixels = writeExr("/tmp/never.exr", empty);
    ASSERT_FALSE(noPixels);
    EXPECT_NE(noPixels.error().message.find("/tmp/never.exr"), std::string::npos);

    const ImageF image = gradient(4, 4);
    ImageF wrongSize = gradient(2, 2);
    EXPECT_FALSE(writeExr("/tmp/never.exr", image, &wrongSize));

    const Status unwritable = writeExr("/proc/penumbra/none.exr", image);
    ASSERT_FALSE(unwritable);
    EXPECT_NE(unwritable.error().message.find("/proc/penumbra/none.exr"), std::string::npos);
}

} // namespace
} // namespace penumbra
