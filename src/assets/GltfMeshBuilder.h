// SPDX-License-Identifier: MIT
#pragma once
#include "assets/LoadBudget.h"
#include "penumbra/core/ModelData.h"
#include "penumbra/core/Result.h"

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace penumbra {

// glTF primitive modes that become triangle lists: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN.
inline bool isBuiltPrimitiveMode(int mode) { return mode == 4 || mode == 5 || mode == 6; }

// Turns validated glTF meshes into MeshData: triangle lists, finite attributes, unit normals,
// generated normals and tangents where missing. Undrawable primitives are skipped with a warning.
class GltfMeshBuilder {
public:
    // All references must outlive this object.
    GltfMeshBuilder(const tinygltf::Model& model, const std::string& fileName, LoadBudget& budget);

    // Precondition: GltfValidator::run() succeeded on the model. Fails only on the budget.
    Result<ModelMesh> build(size_t meshIndex);
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    Result<std::optional<ModelPrimitive>> buildPrimitive(size_t meshIndex, size_t primitiveIndex);
    std::vector<uint32_t> readTriangles(const std::string& where, int mode, int indicesAccessor,
                                        size_t vertexCount);
    void sanitize(const std::string& where, bool hasNormals, bool hasTangents, MeshData& mesh);
    Error budgetError(const std::string& where) const;
    void warn(const std::string& where, const std::string& what);

    const tinygltf::Model& mModel;
    const std::string& mFileName;
    LoadBudget& mBudget;
    std::vector<std::string> mWarnings;
};

} // namespace penumbra
