// SPDX-License-Identifier: MIT
#include "assets/GltfContainer.h"

#include <cstring>

namespace penumbra {
namespace {

constexpr uint32_t kGlbHeaderBytes = 12;
constexpr uint32_t kChunkHeaderBytes = 8;
constexpr uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

uint32_t readU32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

} // namespace

bool isGlb(const uint8_t* data, size_t size) { return size >= 4 && std::memcmp(data, "glTF", 4) == 0; }

Status checkGlbContainer(const uint8_t* data, size_t size, const std::string& name) {
    const std::string prefix = name + ": ";
    if (size < kGlbHeaderBytes + kChunkHeaderBytes) {
        return Error{prefix + "truncated GLB: " + std::to_string(size) + " bytes, the headers need 20"};
    }
    const uint32_t version = readU32(data + 4);
    const uint64_t length = readU32(data + 8);
    if (version != 2) return Error{prefix + "GLB version " + std::to_string(version) + " is not 2"};
    if (length > size) {
        return Error{prefix + "truncated GLB: the header declares " + std::to_string(length) +
                     " bytes, the file has " + std::to_string(size)};
    }
    const uint64_t jsonLength = readU32(data + 12);
    if (readU32(data + 16) != kJsonChunk) return Error{prefix + "GLB: the first chunk is not JSON"};
    const uint64_t jsonEnd = kGlbHeaderBytes + kChunkHeaderBytes + jsonLength;
    if (jsonLength == 0 || jsonEnd > length) {
        return Error{prefix + "GLB: JSON chunk of " + std::to_string(jsonLength) +
                     " bytes does not fit the declared " + std::to_string(length) + " bytes"};
    }
    if (jsonEnd == length) return Status::success();
    if (jsonEnd + kChunkHeaderBytes > length)
        return Error{prefix + "GLB: truncated chunk header after the JSON chunk"};
    const uint64_t binLength = readU32(data + jsonEnd);
    if (readU32(data + jsonEnd + 4) != kBinChunk) return Error{prefix + "GLB: the second chunk is not BIN"};
    if (binLength == 0) return Error{prefix + "GLB: the BIN chunk is empty (length 0)"};
    if (jsonEnd + kChunkHeaderBytes + binLength > length) {
        return Error{prefix + "GLB: BIN chunk of " + std::to_string(binLength) + " bytes runs past the declared " +
                     std::to_string(length) + " bytes"};
    }
    return Status::success();
}

JsonText gltfJsonText(const uint8_t* data, size_t size) {
    if (!isGlb(data, size)) return {reinterpret_cast<const char*>(data), size};
    return {reinterpret_cast<const char*>(data + kGlbHeaderBytes + kChunkHeaderBytes), size_t(readU32(data + 12))};
}

std::optional<size_t> excessiveJsonNesting(const JsonText& json, uint32_t limit) {
    uint32_t depth = 0;
    bool inString = false;
    bool escaped = false;
    for (size_t i = 0; i < json.size; ++i) {
        const char c = json.text[i];
        if (inString) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                inString = false;
            }
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

} // namespace penumbra
