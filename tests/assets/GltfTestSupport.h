// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ModelData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace penumbra::test {

inline const std::filesystem::path kAssimpGltfDir = "/usr/share/assimp/models/glTF2";

// "" when the model keeps every promise of ModelData.h, else the first broken one.
inline std::string modelProblem(const Model& model) {
    auto finite3 = [](const glm::vec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            const ModelPrimitive& primitive = model.meshes[m].primitives[p];
            const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
            const MeshData& mesh = primitive.mesh;
            if (mesh.vertices.empty() || mesh.indices.empty()) return where + ": empty";
            if (mesh.indices.size() % 3 != 0) return where + ": index count not a multiple of 3";
            for (uint32_t index : mesh.indices) {
                if (index >= mesh.vertices.size()) return where + ": index out of range";
            }
            for (const Vertex& v : mesh.vertices) {
                if (!finite3(v.position) || !finite3(v.normal) || !std::isfinite(v.uv.x) ||
                    !std::isfinite(v.uv.y) || !finite3(glm::vec3(v.tangent)) || !std::isfinite(v.tangent.w)) {
                    return where + ": non-finite vertex data";
                }
                if (std::abs(glm::length(v.normal) - 1.0f) > 1e-3f) return where + ": normal not unit length";
                if (std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) > 1e-3f) {
                    return where + ": tangent not unit";
                }
                if (std::abs(v.tangent.w) != 1.0f) return where + ": tangent.w not +-1";
            }
            if (primitive.material < -1 || primitive.material >= int(model.materials.size())) {
                return where + ": material";
            }
        }
    }
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        const ModelNode& node = model.nodes[i];
        if (node.parent >= int(i) || node.parent < -1) return "nodes[" + std::to_string(i) + "]: parent order";
        if (node.mesh < -1 || node.mesh >= int(model.meshes.size())) {
            return "nodes[" + std::to_string(i) + "]: mesh";
        }
    }
    const int textureCount = int(model.textures.size());
    for (const ModelMaterial& material : model.materials) {
        for (int texture : {material.baseColorTexture, material.metallicRoughnessTexture, material.normalTexture,
                            material.emissiveTexture}) {
            if (texture < -1 || texture >= textureCount) return "material '" + material.name + "': texture index";
        }
    }
    for (const ModelTexture& texture : model.textures) {
        if (texture.image.width == 0 ||
            texture.image.rgba.size() != size_t(texture.image.width) * texture.image.height * 4) {
            return "texture '" + texture.name + "': bad image";
        }
    }
    if (!finite3(model.boundsMin) || !finite3(model.boundsMax)) return "bounds not finite";
    if (glm::any(glm::greaterThan(model.boundsMin, model.boundsMax))) return "bounds min > max";
    return {};
}

inline size_t vertexCount(const Model& model) {
    size_t count = 0;
    for (const ModelMesh& mesh : model.meshes) {
        for (const ModelPrimitive& primitive : mesh.primitives) count += primitive.mesh.vertices.size();
    }
    return count;
}

inline size_t indexCount(const Model& model) {
    size_t count = 0;
    for (const ModelMesh& mesh : model.meshes) {
        for (const ModelPrimitive& primitive : mesh.primitives) count += primitive.mesh.indices.size();
    }
    return count;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

inline bool anyWarningContains(const Model& model, const std::string& part) {
    return std::any_of(model.warnings.begin(), model.warnings.end(),
                       [&](const std::string& w) { return contains(w, part); });
}

inline std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "penumbra-gltf-XXXXXX").string();
        const char* made = ::mkdtemp(pattern.data());
        EXPECT_NE(made, nullptr);
        mPath = made ? made : pattern;
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(mPath, ec);
    }
    const std::filesystem::path& path() const { return mPath; }
    std::string file(const std::string& name) const { return (mPath / name).string(); }

private:
    std::filesystem::path mPath;
};

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    ASSERT_TRUE(out.good()) << path;
}

inline void writeText(const std::string& path, const std::string& text) {
    writeBytes(path, std::vector<uint8_t>(text.begin(), text.end()));
}

inline std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

template <class T>
void appendValues(std::vector<uint8_t>& bytes, std::initializer_list<T> values) {
    for (T value : values) {
        uint8_t raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        bytes.insert(bytes.end(), raw, raw + sizeof(T));
    }
}

inline void appendU32(std::vector<uint8_t>& bytes, uint32_t value) { appendValues<uint32_t>(bytes, {value}); }

// GLB container around `json` (space-padded) and, unless omitted, a BIN chunk (zero-padded).
inline std::vector<uint8_t> makeGlb(std::string json, std::vector<uint8_t> bin, bool withBinChunk = true) {
    while (json.size() % 4 != 0) json += ' ';
    while (bin.size() % 4 != 0) bin.push_back(0);
    const size_t total = 12 + 8 + json.size() + (withBinChunk ? 8 + bin.size() : 0);
    std::vector<uint8_t> glb = {'g', 'l', 'T', 'F'};
    appendU32(glb, 2);
    appendU32(glb, uint32_t(total));
    appendU32(glb, uint32_t(json.size()));
    appendU32(glb, 0x4E4F534A);
    glb.insert(glb.end(), json.begin(), json.end());
    if (withBinChunk) {
        appendU32(glb, uint32_t(bin.size()));
        appendU32(glb, 0x004E4942);
        glb.insert(glb.end(), bin.begin(), bin.end());
    }
    return glb;
}

} // namespace penumbra::test
