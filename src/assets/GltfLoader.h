// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ModelData.h"
#include "penumbra/core/Result.h"

#include <cstdint>
#include <string>

namespace penumbra {

struct GltfLoadOptions {
    // Largest single file read: the .gltf/.glb itself, each external buffer and image file.
    uint64_t maxFileBytes = uint64_t(512) << 20;
    // Budget for everything one load reads or produces: file bytes, decoded pixels, vertex and
    // index data. Exceeding it fails the load instead of exhausting memory.
    uint64_t maxTotalBytes = uint64_t(2) << 30;
    uint32_t maxNodes = 100000;
    uint32_t maxDepth = 64; // node hierarchy depth; a root node has depth 1
    // false: external URIs must resolve (after symlinks) inside the model file's folder.
    bool allowOutsideFolder = false;
};

// Loads a glTF 2.0 model (.gltf with external or data: URIs, or .glb) and validates it
// completely before use. Never throws; user-caused failures come back as an Error naming the
// file and the offending object. Keeps no state between calls.
Result<Model> loadGltf(const std::string& path, const GltfLoadOptions& options = {});

} // namespace penumbra
