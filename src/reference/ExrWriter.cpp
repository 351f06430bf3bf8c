// SPDX-License-Identifier: MIT
#include "reference/ExrWriter.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <exception>
#include <filesystem>
#include <system_error>

namespace penumbra {
namespace {

Error exrError(const std::string& path, const std::string& reason) { return Error{path + ": " + reason}; }

bool consistent(const ImageF& image) {
    return image.width > 0 && image.height > 0 && image.rgba.size() == size_t(image.width) * image.height * 4;
}

void addChannels(Imf::Header& header, Imf::FrameBuffer& frame, const ImageF& image, const char* const names[4]) {
    const size_t xStride = 4 * sizeof(float), yStride = xStride * image.width;
    for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
        // OpenEXR's Slice takes a mutable pointer but only reads it for output.
        char* base = reinterpret_cast<char*>(const_cast<float*>(image.rgba.data() + c));
        frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, xStride, yStride));
    }
}

} // namespace

Status writeExr(const std::string& path, const ImageF& image, const ImageF* standardError) {
    if (!consistent(image)) return exrError(path, "the image is empty or its pixel buffer does not match its size");
    if (image.width > kMaxImageSide || image.height > kMaxImageSide)
        return exrError(path, "cannot write " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                  " pixels (limit " + std::to_string(kMaxImageSide) + " per side)");
    if (standardError && (!consistent(*standardError) || standardError->width != image.width ||
                          standardError->height != image.height))
        return exrError(path, "the standard error image does not match the image's size");

    const std::filesystem::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) {
        std::filesystem::create_directories(target.parent_path(), ec);
        if (ec) return exrError(path, "cannot create its folder: " + ec.message());
    }
    const std::filesystem::path temporary = target.string() + ".tmp";
    try {
        Imf::Header header(int(image.width), int(image.height));
        header.compression() = Imf::ZIP_COMPRESSION;
        Imf::FrameBuffer frame;
        static constexpr const char* kColor[4] = {"R", "G", "B", "A"};
        static constexpr const char* kError[4] = {"stderr.R", "stderr.G", "stderr.B", "stderr.Y"};
        addChannels(header, frame, image, kColor);
        if (standardError) addChannels(header, frame, *standardError, kError);
        Imf::OutputFile file(temporary.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(int(image.height));
    } catch (const std::exception& e) {
        std::filesystem::remove(temporary, ec);
        return exrError(path, std::string("OpenEXR: ") + e.what());
    }
    std::filesystem::rename(temporary, target, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(temporary, ec);
        return exrError(path, "cannot rename the temporary file over it: " + reason);
    }
    return Status::success();
}

} // namespace penumbra
