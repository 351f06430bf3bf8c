// SPDX-License-Identifier: MIT
#pragma once
#include "assets/GltfContainer.h"
#include "penumbra/core/Result.h"

#include <string>

namespace penumbra {

// The glTF version the loader implements; files whose asset.minVersion is newer are refused.
inline constexpr int kGltfMajorVersion = 2;
inline constexpr int kGltfMinorVersion = 0;

// Reads asset.version and asset.minVersion from the JSON before tinygltf parses it, which would
// take a glTF 1.0 file for an empty 2.0 one. Refuses a major version other than 2, a version
// that is not a "MAJOR.MINOR" string, and a minVersion above 2.0. Leaves JSON syntax errors and
// a missing "asset" object to tinygltf's own messages. `fileName` prefixes the error message.
Status checkGltfVersion(const JsonText& json, const std::string& fileName);

} // namespace penumbra
