// SPDX-License-Identifier: MIT
#include "assets/GltfFileAccess.h"

#include <tiny_gltf.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <optional>
#include <system_error>
#include <utility>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

std::string errnoText(int code) { return std::error_code(code, std::generic_category()).message(); }

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : mFd(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (mFd >= 0) ::close(mFd);
    }
    int get() const { return mFd; }
    bool valid() const { return mFd >= 0; }

private:
    int mFd;
};

std::optional<std::string> fileTypeProblem(mode_t mode) {
    if (S_ISREG(mode)) return std::nullopt;
    if (S_ISDIR(mode)) return "is a directory, not a regular file";
    if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
    return "is not a regular file";
}

bool isInside(const fs::path& resolved, const fs::path& folder) {
    fs::path relative = resolved.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

} // namespace

GltfFileAccess::GltfFileAccess(fs::path folder, const GltfLoadOptions& options, LoadBudget& budget)
    : mFolder(std::move(folder)), mPrefix(mFolder.string()), mOptions(options), mBudget(budget) {
    if (mPrefix.empty() || mPrefix.back() != '/') mPrefix += '/';
}

Result<std::vector<uint8_t>> GltfFileAccess::readFile(const std::string& path, const std::string& name) {
    // stat before open: opening a device can have side effects; O_NONBLOCK keeps a FIFO that
    // appears in between from blocking open(), and fstat re-checks the opened object.
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return Error{name + ": cannot open: " + errnoText(errno)};
    if (auto problem = fileTypeProblem(info.st_mode)) return Error{name + ": " + *problem};
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
    if (!fd.valid()) return Error{name + ": cannot open: " + errnoText(errno)};
    if (::fstat(fd.get(), &info) != 0) return Error{name + ": cannot stat: " + errnoText(errno)};
    if (auto problem = fileTypeProblem(info.st_mode)) return Error{name + ": " + *problem};
    if (info.st_size <= 0) return Error{name + ": file is empty"};
    const auto size = uint64_t(info.st_size);
    if (size > mOptions.maxFileBytes) {
        return Error{name + ": size " + std::to_string(size) + " bytes exceeds the limit of " +
                     std::to_string(mOptions.maxFileBytes) + " bytes (maxFileBytes)"};
    }
    if (!mBudget.take(size)) {
        return Error{name + ": reading " + std::to_string(size) + " more bytes exceeds the load budget of " +
                     std::to_string(mBudget.limit()) + " bytes (maxTotalBytes)"};
    }

    std::vector<uint8_t> bytes(size_t(size), 0);
    size_t filled = 0;
    while (filled < bytes.size()) {
        ssize_t got = ::read(fd.get(), bytes.data() + filled, bytes.size() - filled);
        if (got < 0) {
            if (errno == EINTR) continue;
            return Error{name + ": cannot read: " + errnoText(errno)};
        }
        if (got == 0) break; // The file shrank after fstat: keep what is there.
        filled += size_t(got);
    }
    mBudget.give(size - filled);
    bytes.resize(filled);
    if (bytes.empty()) return Error{name + ": file is empty"};
    return bytes;
}

tinygltf::FsCallbacks GltfFileAccess::callbacks() {
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &GltfFileAccess::fileExists;
    callbacks.ExpandFilePath = &GltfFileAccess::expandFilePath;
    callbacks.ReadWholeFile = &GltfFileAccess::readWholeFile;
    callbacks.WriteWholeFile = &GltfFileAccess::writeWholeFile;
    callbacks.user_data = this;
    return callbacks;
}

// Failures return an empty Error; reasons worth reporting go to mRefusals. tinygltf also tries
// each URI relative to the working directory: that candidate is refused silently.
Result<fs::path> GltfFileAccess::resolve(const std::string& candidate) {
    if (candidate.rfind(mPrefix, 0) != 0) return Error{};
    const std::string uri = candidate.substr(mPrefix.size());
    if (uri.empty()) return Error{};
    if (uri.find('\0') != std::string::npos) {
        refuse("URI '" + uri.substr(0, uri.find('\0')) + "...' contains a NUL byte");
        return Error{};
    }
    std::error_code ec;
    fs::path resolved = fs::weakly_canonical(mFolder / uri, ec);
    if (ec) {
        refuse("URI '" + uri + "': cannot resolve: " + ec.message());
        return Error{};
    }
    if (!mOptions.allowOutsideFolder && !isInside(resolved, mFolder)) {
        refuse("URI '" + uri + "' resolves to '" + resolved.string() + "', outside the model folder '" +
               mFolder.string() + "'");
        return Error{};
    }
    struct stat info {};
    if (::stat(resolved.c_str(), &info) != 0) return Error{}; // tinygltf reports "File not found"
    if (auto problem = fileTypeProblem(info.st_mode)) {
        refuse("URI '" + uri + "' " + *problem);
        return Error{};
    }
    if (uint64_t(info.st_size) > mOptions.maxFileBytes) {
        refuse("URI '" + uri + "': size " + std::to_string(info.st_size) + " bytes exceeds the limit of " +
               std::to_string(mOptions.maxFileBytes) + " bytes (maxFileBytes)");
        return Error{};
    }
    return resolved;
}

void GltfFileAccess::refuse(const std::string& why) {
    if (std::find(mRefusals.begin(), mRefusals.end(), why) == mRefusals.end()) mRefusals.push_back(why);
}

bool GltfFileAccess::fileExists(const std::string& path, void* self) {
    try {
        return static_cast<GltfFileAccess*>(self)->resolve(path).ok();
    } catch (...) {
        return false;
    }
}

std::string GltfFileAccess::expandFilePath(const std::string& path, void*) { return path; }

bool GltfFileAccess::readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                                   void* self) {
    try {
        auto* access = static_cast<GltfFileAccess*>(self);
        Result<fs::path> resolved = access->resolve(path);
        if (!resolved) {
            if (err) *err += "refused";
            return false;
        }
        const std::string uri = path.substr(access->mPrefix.size());
        Result<std::vector<uint8_t>> bytes = access->readFile(resolved->string(), "'" + uri + "'");
        if (!bytes) {
            if (err) *err += bytes.error().message;
            access->refuse(bytes.error().message);
            return false;
        }
        *out = std::move(*bytes);
        return true;
    } catch (...) {
        if (err) *err += "out of memory reading '" + path + "'";
        return false;
    }
}

bool GltfFileAccess::writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                                    void*) {
    if (err) *err += "writing files is not supported while loading";
    return false;
}

} // namespace penumbra
