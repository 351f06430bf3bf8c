// SPDX-License-Identifier: MIT
#pragma once
#include "assets/GltfLoader.h"
#include "assets/LoadBudget.h"
#include "penumbra/core/Result.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tinygltf {
struct FsCallbacks;
}

namespace penumbra {

// File access for one model load: tinygltf's FsCallbacks are routed here so that every external
// URI is confined to the model's folder, must be a regular file and is counted against the caps.
class GltfFileAccess {
public:
    // `folder`: canonical absolute folder of the model file. Both references must outlive this.
    GltfFileAccess(std::filesystem::path folder, const GltfLoadOptions& options, LoadBudget& budget);

    // Reads a whole regular file (not a directory, FIFO, device or socket) within the caps.
    Result<std::vector<uint8_t>> readFile(const std::string& path, const std::string& nameForErrors);
    // Callbacks for TinyGLTF::SetFsCallbacks; valid while this object lives. Writing is refused.
    tinygltf::FsCallbacks callbacks();
    // The folder as tinygltf's base_dir: every candidate path tinygltf builds starts with it.
    std::string baseDir() const { return mFolder.string(); }
    // Why external files were refused (one line each, deduplicated), for error messages.
    const std::vector<std::string>& refusals() const { return mRefusals; }

private:
    Result<std::filesystem::path> resolve(const std::string& candidate);
    void refuse(const std::string& why);

    static bool fileExists(const std::string& path, void* self);
    static std::string expandFilePath(const std::string& path, void* self);
    static bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                              void* self);
    static bool writeWholeFile(std::string* err, const std::string& path,
                               const std::vector<unsigned char>& contents, void* self);

    std::filesystem::path mFolder;
    std::string mPrefix; // mFolder with a trailing '/'
    const GltfLoadOptions& mOptions;
    LoadBudget& mBudget;
    std::vector<std::string> mRefusals;
};

} // namespace penumbra
