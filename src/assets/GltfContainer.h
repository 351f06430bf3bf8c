// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace penumbra {

// Checks on the raw file before tinygltf sees it, with messages clearer than tinygltf's.

// True when the bytes start with the GLB magic "glTF".
bool isGlb(const uint8_t* data, size_t size);

// Header, version and chunk lengths of a GLB; `name` prefixes the error messages.
Status checkGlbContainer(const uint8_t* data, size_t size, const std::string& name);

// The JSON text of a .gltf, or the JSON chunk of a checked GLB.
struct JsonText {
    const char* text = nullptr;
    size_t size = 0;
};
JsonText gltfJsonText(const uint8_t* data, size_t size);

// Offset of the first '[' or '{' (outside strings) nested deeper than `limit`, if any.
// tinygltf 2.7.0 converts "extras" and "extensions" recursively (ParseJsonAsValue), so deep
// nesting would overflow the stack there.
std::optional<size_t> excessiveJsonNesting(const JsonText& json, uint32_t limit);

} // namespace penumbra
