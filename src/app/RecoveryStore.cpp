// SPDX-License-Identifier: MIT
#include "app/RecoveryStore.h"

#include "scene/SceneFile.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace penumbra {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSuffix = ".recovery.json";

// A file name from a scene name or path: its stem, with anything but letters, digits, '-' and
// '_' replaced.
std::string fileStem(const std::string& sceneName) {
    std::string stem = fs::path(sceneName).stem().string();
    if (stem.empty()) stem = "scene";
    for (char& c : stem)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
    return stem;
}

} // namespace

std::string RecoveryStore::defaultDirectory() {
    if (const char* d = std::getenv("PENUMBRA_RECOVERY_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_STATE_HOME"); d && *d) return std::string(d) + "/penumbra/recovery";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/state/penumbra/recovery";
    return "/tmp/penumbra-recovery";
}

std::string RecoveryStore::pathFor(const std::string& sceneName) const {
    return mDirectory + "/" + fileStem(sceneName) + kSuffix;
}

Result<std::string> RecoveryStore::write(const std::string& sceneName, const SceneDescription& scene) const {
    std::error_code ec;
    fs::create_directories(mDirectory, ec);
    if (ec) return Error{"recovery: cannot create " + mDirectory + ": " + ec.message()};
    const std::string path = pathFor(sceneName);
    if (Status s = saveSceneFileAtomic(path, scene); !s) return s.error();
    return path;
}

std::vector<std::string> RecoveryStore::pending() const {
    std::vector<std::pair<fs::file_time_type, std::string>> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(mDirectory, ec)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file(ec) || name.size() <= std::char_traits<char>::length(kSuffix) ||
            name.compare(name.size() - std::char_traits<char>::length(kSuffix), std::string::npos, kSuffix) != 0)
            continue;
        found.push_back({entry.last_write_time(ec), entry.path().string()});
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<std::string> out;
    for (auto& [t, p] : found) out.push_back(std::move(p));
    return out;
}

void RecoveryStore::discard(const std::string& sceneName) const {
    std::error_code ec;
    fs::remove(pathFor(sceneName), ec);
    fs::remove(pathFor(sceneName) + ".bak", ec);
}

} // namespace penumbra
