// SPDX-License-Identifier: MIT
#pragma once
#include "../../src/assets/GltfLoader.h"

#include "assets/GltfTestSupport.h"

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::test {

// One triangle: positions (0,0,0) (1,0,0) (0,1,0) at bytes 0..36, uint16 indices 0 1 2 at 36..42.
inline std::vector<uint8_t> triangleBin() {
    std::vector<uint8_t> bin;
    appendValues<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    appendValues<uint16_t>(bin, {0, 1, 2, 0});
    return bin;
}

// A valid one-triangle glTF whose parts tests replace with hostile ones.
struct TriangleGltf {
    std::string bufferUri = "triangle.bin"; // empty: GLB-internal buffer
    uint64_t byteLength = 44;
    std::string attributes = R"({"POSITION":0})";
    std::string indices = R"(,"indices":1)";
    std::string mode;
    std::string accessors = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                                {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";
    std::string bufferViews =
        R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])";
    std::string nodes = R"([{"mesh":0}])";
    std::string sceneNodes = "[0]";
    std::string asset = R"({"version":"2.0"})";
    std::string extra; // further top-level members, each followed by a comma

    std::string json() const {
        const std::string uri = bufferUri.empty() ? "" : R"("uri":")" + bufferUri + R"(",)";
        return R"({"asset":)" + asset + "," + extra + R"("scene":0,"scenes":[{"nodes":)" + sceneNodes +
               R"(}],"nodes":)" + nodes + R"(,"meshes":[{"primitives":[{"attributes":)" + attributes + indices +
               mode + R"(}]}],"accessors":)" + accessors + R"(,"bufferViews":)" + bufferViews +
               R"(,"buffers":[{)" + uri + R"("byteLength":)" + std::to_string(byteLength) + "}]}";
    }
};

// Writes model.gltf (+ triangle.bin) into `folder` and loads it.
inline Result<Model> loadTriangle(const std::filesystem::path& folder, const TriangleGltf& gltf,
                                  const GltfLoadOptions& options = {}) {
    writeBytes((folder / "triangle.bin").string(), triangleBin());
    writeText((folder / "model.gltf").string(), gltf.json());
    return loadGltf((folder / "model.gltf").string(), options);
}

inline std::string chainOfNodes(int count) {
    std::string nodes = "[";
    for (int i = 0; i < count; ++i) {
        nodes += i + 1 < count ? R"({"children":[)" + std::to_string(i + 1) + "]}," : R"({"mesh":0}])";
    }
    return nodes;
}

} // namespace penumbra::test
