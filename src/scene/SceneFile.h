// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace penumbra {

// Scene files ("format": "penumbra-scene") larger than this, or nested deeper, are refused
// before a JSON document is built.
inline constexpr size_t kMaxSceneFileBytes = size_t(16) << 20;
inline constexpr size_t kMaxSceneNestingDepth = 64;

// Parses and validates a scene document. Errors name `nameForErrors` and the place:
// "name:line:column: message" for JSON syntax, "name: /json/pointer: message" for content.
// Unknown keys are not errors; they land in SceneDescription::warnings.
Result<SceneDescription> parseScene(std::string_view json, const std::string& nameForErrors);
// Reads a regular file of at most kMaxSceneFileBytes and parses it; errors name `path`.
Result<SceneDescription> loadSceneFile(const std::string& path);

// Pretty JSON with a fixed key order, ending in a newline. parseScene(serializeScene(d)) equals d
// except for `version` (always kSceneFormatVersion), `warnings` (empty) and what is not written:
// primitive fields that the primitive's kind does not use, and the waves of a height function
// that is not "waves". Strings that are not valid UTF-8 get U+FFFD in place of the bad bytes.
// Returns an empty string only when memory runs out.
std::string serializeScene(const SceneDescription& scene);

// Replaces `path` atomically and durably with serializeScene(scene): a temporary file in the same
// folder is written and fsynced, the current file is kept as "<path>.bak", the temporary file is
// renamed over `path` and the folder is fsynced. At every instant `path` holds either the old or
// the new complete file. Refuses to overwrite a scene file whose version is newer than
// kSceneFormatVersion. A symbolic link at `path` is followed (the link stays). On failure the
// error names the path and the system's reason, the temporary file is removed and `path` is
// unchanged.
Status saveSceneFileAtomic(const std::string& path, const SceneDescription& scene);

} // namespace penumbra
