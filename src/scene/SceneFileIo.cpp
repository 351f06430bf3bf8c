// SPDX-License-Identifier: MIT
#include "scene/SceneFile.h"

#include "scene/JsonDocument.h"
#include "scene/SafeFileIo.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cerrno>
#include <exception>
#include <system_error>

namespace penumbra {
namespace {

// The version a scene document declares, or 0 when it is not readable as one.
double declaredVersion(std::string_view text, const std::string& path) {
    auto doc = parseJsonDocument(text, path, kMaxSceneNestingDepth);
    if (!doc || !doc->is_object()) return 0.0;
    const auto it = doc->find("version");
    return it != doc->end() && it->is_number() ? it->get<double>() : 0.0;
}

// Saving must never replace a file this build cannot read back; anything else (a damaged scene,
// another file) may be replaced since it is kept as "<path>.bak".
Status checkOverwritable(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int error = errno;
        if (error == ENOENT) return {};
        return Error{path + ": cannot inspect: " + std::system_category().message(error)};
    }
    auto existing = readRegularFile(path, kMaxSceneFileBytes);
    if (!existing) return Error{existing.error().message + " (not overwriting it: its version cannot be checked)"};
    const double version = declaredVersion(*existing, path);
    if (version > kSceneFormatVersion)
        return Error{path + ": not overwriting it: written by a newer Penumbra: version " +
                     (version < 1e15 ? std::to_string(static_cast<long long>(version)) : std::string("above 10^15")) + ", this build reads up to " +
                     std::to_string(kSceneFormatVersion)};
    return {};
}

} // namespace

Result<SceneDescription> loadSceneFile(const std::string& path) {
    try {
        auto text = readRegularFile(path, kMaxSceneFileBytes);
        if (!text) return text.error();
        return parseScene(*text, path);
    } catch (const std::exception& e) {
        return Error{path + ": cannot read the scene: " + e.what()};
    }
}

Status saveSceneFileAtomic(const std::string& path, const SceneDescription& scene) {
    try {
        if (Status s = checkOverwritable(path); !s) return s;
        const std::string text = serializeScene(scene);
        if (text.empty()) return Error{path + ": cannot save: out of memory"};
        return writeFileAtomic(path, text, /*keepBackup=*/true);
    } catch (const std::exception& e) {
        return Error{path + ": cannot save: " + e.what()};
    }
}

} // namespace penumbra
