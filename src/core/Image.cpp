// SPDX-License-Identifier: MIT
#include "penumbra/core/Image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

enum class Format { Png, Jpeg, Bmp };

struct Magic {
    Format format;
    const char* name;
    const uint8_t* bytes;
    size_t size;
};

constexpr uint8_t kPngMagic[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr uint8_t kJpegMagic[] = {0xFF, 0xD8, 0xFF};
constexpr uint8_t kBmpMagic[] = {'B', 'M'};

// TGA has no signature and Radiance HDR is float data, so neither is accepted here.
constexpr Magic kAllowedFormats[] = {
    {Format::Png, "PNG", kPngMagic, sizeof(kPngMagic)},
    {Format::Jpeg, "JPEG", kJpegMagic, sizeof(kJpegMagic)},
    {Format::Bmp, "BMP", kBmpMagic, sizeof(kBmpMagic)},
};

Error imageError(const std::string& name, const std::string& why) {
    return Error{"image '" + name + "': " + why};
}

std::string stbReason() {
    const char* reason = stbi_failure_reason();
    return reason ? reason : "unknown stb_image error";
}

std::string errnoText(int code) { return std::error_code(code, std::generic_category()).message(); }

const Magic* detectFormat(const uint8_t* data, size_t size) {
    for (const Magic& magic : kAllowedFormats) {
        if (size >= magic.size && std::memcmp(data, magic.bytes, magic.size) == 0) return &magic;
    }
    return nullptr;
}

struct Dimensions {
    uint64_t width = 0;
    uint64_t height = 0;
};

uint32_t readBigEndian(const uint8_t* p, int bytes) {
    uint32_t value = 0;
    for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
    return value;
}

uint32_t readLittleEndian(const uint8_t* p, int bytes) {
    uint32_t value = 0;
    for (int i = bytes - 1; i >= 0; --i) value = (value << 8) | p[i];
    return value;
}

std::optional<Dimensions> jpegDimensions(const uint8_t* data, size_t size) {
    size_t pos = 2;
    while (pos + 4 <= size) {
        if (data[pos] != 0xFF) return std::nullopt;
        uint8_t marker = data[pos + 1];
        if (marker == 0xFF) { // fill byte
            ++pos;
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) { // no length field
            pos += 2;
            continue;
        }
        size_t length = readBigEndian(data + pos + 2, 2);
        bool startOfFrame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (startOfFrame) {
            if (length < 7 || pos + 9 > size) return std::nullopt;
            return Dimensions{readBigEndian(data + pos + 7, 2), readBigEndian(data + pos + 5, 2)};
        }
        if (marker == 0xD9 || marker == 0xDA || length < 2) return std::nullopt;
        pos += 2 + length;
    }
    return std::nullopt;
}

// Dimensions straight from the header, so limits apply even where stb_image's own header
// scan refuses large images with a vaguer reason.
std::optional<Dimensions> headerDimensions(Format format, const uint8_t* data, size_t size) {
    switch (format) {
    case Format::Png:
        if (size < 24 || std::memcmp(data + 12, "IHDR", 4) != 0) return std::nullopt;
        return Dimensions{readBigEndian(data + 16, 4), readBigEndian(data + 20, 4)};
    case Format::Bmp: {
        if (size < 26) return std::nullopt;
        if (readLittleEndian(data + 14, 4) == 12) { // BITMAPCOREHEADER: 16-bit fields
            return Dimensions{readLittleEndian(data + 18, 2), readLittleEndian(data + 20, 2)};
        }
        // Signed 32-bit; a negative height means top-down rows.
        auto width = int32_t(readLittleEndian(data + 18, 4));
        auto height = int32_t(readLittleEndian(data + 22, 4));
        return Dimensions{uint64_t(std::abs(int64_t(width))), uint64_t(std::abs(int64_t(height)))};
    }
    case Format::Jpeg: return jpegDimensions(data, size);
    }
    return std::nullopt;
}

bool withinLimits(Dimensions d) {
    return d.width > 0 && d.height > 0 && d.width <= kMaxImageSide && d.height <= kMaxImageSide &&
           d.width * d.height <= kMaxImagePixels;
}

Error dimensionError(const std::string& name, const char* format, Dimensions d) {
    return imageError(name, std::string(format) + " dimensions " + std::to_string(d.width) + "x" +
                                std::to_string(d.height) + " outside the limit of 1.." +
                                std::to_string(kMaxImageSide) + " per side and " +
                                std::to_string(kMaxImagePixels) + " pixels");
}

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : mFd(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() { closeNow(); }

    int get() const { return mFd; }
    bool valid() const { return mFd >= 0; }
    // Returns the errno of a failed close, 0 on success.
    int closeNow() {
        if (mFd < 0) return 0;
        int result = ::close(mFd);
        mFd = -1;
        return result == 0 ? 0 : errno;
    }

private:
    int mFd;
};

struct StbDeleter {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

void appendToVector(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    const auto* begin = static_cast<const uint8_t*>(data);
    bytes->insert(bytes->end(), begin, begin + size);
}

// Returns 0 or the errno of the failed write.
int writeAll(int fd, const uint8_t* data, size_t size) {
    while (size > 0) {
        ssize_t written = ::write(fd, data, size);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += written;
        size -= size_t(written);
    }
    return 0;
}

Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
    fs::path target(path);
    fs::path folder = target.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return imageError(path, "cannot create folder '" + folder.string() + "': " + ec.message());

    // Built by append: GCC 12 reports a false -Wrestrict for "literal" + std::string here.
    std::string tempLeaf = ".";
    tempLeaf.append(target.filename().string()).append(".tmp.XXXXXX");
    std::string tempName = (folder / tempLeaf).string();
    FileDescriptor fd(::mkstemp(tempName.data()));
    if (!fd.valid()) return imageError(path, "cannot create temporary file '" + tempName + "': " + errnoText(errno));

    int failure = ::fchmod(fd.get(), 0644) == 0 ? 0 : errno;
    const char* step = "set permissions of";
    if (failure == 0) {
        failure = writeAll(fd.get(), bytes.data(), bytes.size());
        step = "write";
    }
    if (failure == 0) {
        failure = fd.closeNow();
        step = "close";
    }
    if (failure == 0 && ::rename(tempName.c_str(), path.c_str()) != 0) {
        failure = errno;
        step = "rename temporary file onto";
    }
    if (failure != 0) {
        fd.closeNow();
        ::unlink(tempName.c_str());
        return imageError(path, std::string("cannot ") + step + " file: " + errnoText(failure));
    }
    return Status::success();
}

} // namespace

Status writePng(const std::string& path, const Image8& image) {
    if (image.width == 0 || image.height == 0) return imageError(path, "cannot write an empty image");
    if (image.width > kMaxImageSide || image.height > kMaxImageSide) {
        return imageError(path, "cannot write " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + " pixels (limit " +
                                    std::to_string(kMaxImageSide) + " per side)");
    }
    size_t expectedBytes = size_t(image.width) * image.height * 4;
    if (image.rgba.size() != expectedBytes) {
        return imageError(path, "pixel buffer holds " + std::to_string(image.rgba.size()) + " bytes, " +
                                    std::to_string(image.width) + "x" + std::to_string(image.height) +
                                    " RGBA needs " + std::to_string(expectedBytes));
    }
    std::vector<uint8_t> encoded;
    int ok = stbi_write_png_to_func(appendToVector, &encoded, int(image.width), int(image.height), 4,
                                    image.rgba.data(), int(image.width * 4));
    if (!ok || encoded.empty()) return imageError(path, "PNG encoding failed");
    return writeFileAtomically(path, encoded);
}

Result<Image8> decodeImage8(const uint8_t* data, size_t size, const std::string& nameForErrors) {
    if (data == nullptr || size == 0) return imageError(nameForErrors, "no data (empty file or buffer)");
    if (size >= kMaxImageFileBytes) {
        return imageError(nameForErrors, "size " + std::to_string(size) + " bytes exceeds the limit of " +
                                             std::to_string(kMaxImageFileBytes) + " bytes");
    }
    const Magic* format = detectFormat(data, size);
    if (format == nullptr) {
        return imageError(nameForErrors, "unrecognised format (accepted: PNG, JPEG, BMP by signature)");
    }
    std::optional<Dimensions> declared = headerDimensions(format->format, data, size);
    if (declared && !withinLimits(*declared)) return dimensionError(nameForErrors, format->name, *declared);

    int width = 0;
    int height = 0;
    int channels = 0;
    if (!stbi_info_from_memory(data, int(size), &width, &height, &channels)) {
        return imageError(nameForErrors, format->name + std::string(" header rejected: ") + stbReason());
    }
    Dimensions header{uint64_t(std::max(width, 0)), uint64_t(std::max(height, 0))};
    if (!withinLimits(header)) return dimensionError(nameForErrors, format->name, header);

    // The flip flag is process-wide in stb; the per-thread override keeps row 0 at the top
    // whatever other code set.
    stbi_set_flip_vertically_on_load_thread(0);
    int decodedWidth = 0;
    int decodedHeight = 0;
    std::unique_ptr<stbi_uc, StbDeleter> pixels(
        stbi_load_from_memory(data, int(size), &decodedWidth, &decodedHeight, &channels, 4));
    if (!pixels) return imageError(nameForErrors, "cannot decode: " + stbReason());
    if (decodedWidth != width || decodedHeight != height) {
        return imageError(nameForErrors, "decoded size differs from header size");
    }

    Image8 image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    image.rgba.assign(pixels.get(), pixels.get() + size_t(width) * size_t(height) * 4);
    return image;
}

Result<Image8> readImage8(const std::string& path) {
    // O_NONBLOCK keeps open() from waiting on a FIFO; fstat then rejects anything not regular.
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (!fd.valid()) return imageError(path, "cannot open: " + errnoText(errno));
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) return imageError(path, "cannot stat: " + errnoText(errno));
    if (S_ISDIR(info.st_mode)) return imageError(path, "is a directory, not a regular file");
    if (!S_ISREG(info.st_mode)) return imageError(path, "not a regular file");
    if (info.st_size <= 0) return imageError(path, "file is empty");
    if (uint64_t(info.st_size) >= kMaxImageFileBytes) {
        return imageError(path, "file size " + std::to_string(info.st_size) + " bytes exceeds the limit of " +
                                    std::to_string(kMaxImageFileBytes) + " bytes");
    }

    std::vector<uint8_t> bytes(size_t(info.st_size));
    size_t filled = 0;
    while (filled < bytes.size()) {
        ssize_t got = ::read(fd.get(), bytes.data() + filled, bytes.size() - filled);
        if (got < 0) {
            if (errno == EINTR) continue;
            return imageError(path, "cannot read: " + errnoText(errno));
        }
        if (got == 0) break; // The file shrank after fstat; decode what is there.
        filled += size_t(got);
    }
    bytes.resize(filled);
    return decodeImage8(bytes.data(), bytes.size(), path);
}

} // namespace penumbra
