// SPDX-License-Identifier: MIT
#include "assets/GltfMeshBuilder.h"

#include "assets/GltfAccessors.h"
#include "assets/MeshSanitizer.h"
#include "penumbra/hierarchy/Primitives.h"

#include <tiny_gltf.h>

#include <numeric>
#include <utility>

namespace penumbra {
namespace {

const char* modeName(int mode) {
    switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    default: return "unknown";
    }
}

// Reads one float attribute into every vertex; false when the primitive does not have it.
template <class Apply>
bool readAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const char* semantic,
                   uint32_t components, MeshData& mesh, Apply apply) {
    auto found = primitive.attributes.find(semantic);
    if (found == primitive.attributes.end()) return false;
    const std::vector<float> values = readAccessorFloats(model, found->second);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) apply(mesh.vertices[i], &values[i * components]);
    return true;
}

} // namespace

GltfMeshBuilder::GltfMeshBuilder(const tinygltf::Model& model, const std::string& fileName, LoadBudget& budget)
    : mModel(model), mFileName(fileName), mBudget(budget) {}

Result<ModelMesh> GltfMeshBuilder::build(size_t meshIndex) {
    const tinygltf::Mesh& source = mModel.meshes[meshIndex];
    ModelMesh mesh;
    mesh.name = source.name;
    for (size_t p = 0; p < source.primitives.size(); ++p) {
        Result<std::optional<ModelPrimitive>> primitive = buildPrimitive(meshIndex, p);
        if (!primitive) return primitive.error();
        if (primitive->has_value()) mesh.primitives.push_back(std::move(**primitive));
    }
    return mesh;
}

Result<std::optional<ModelPrimitive>> GltfMeshBuilder::buildPrimitive(size_t meshIndex, size_t primitiveIndex) {
    const tinygltf::Primitive& primitive = mModel.meshes[meshIndex].primitives[primitiveIndex];
    const std::string where =
        "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(primitiveIndex) + "]";
    if (!isBuiltPrimitiveMode(primitive.mode)) {
        warn(where, std::string("mode ") + modeName(primitive.mode) + " (" + std::to_string(primitive.mode) +
                        ") is not supported; primitive skipped");
        return std::optional<ModelPrimitive>{};
    }
    auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        warn(where, "has no POSITION attribute; primitive skipped");
        return std::optional<ModelPrimitive>{};
    }
    const size_t vertexCount = mModel.accessors[size_t(position->second)].count;
    if (!mBudget.take(uint64_t(vertexCount) * sizeof(Vertex))) return budgetError(where);

    ModelPrimitive result;
    result.material = primitive.material;
    MeshData& mesh = result.mesh;
    mesh.vertices.resize(vertexCount);
    readAttribute(mModel, primitive, "POSITION", 3, mesh, [](Vertex& v, const float* p) {
        v.position = {p[0], p[1], p[2]};
    });
    const bool hasNormals = readAttribute(mModel, primitive, "NORMAL", 3, mesh, [](Vertex& v, const float* p) {
        v.normal = {p[0], p[1], p[2]};
    });
    readAttribute(mModel, primitive, "TEXCOORD_0", 2, mesh, [](Vertex& v, const float* p) {
        v.uv = {p[0], p[1]};
    });
    const bool hasTangents = readAttribute(mModel, primitive, "TANGENT", 4, mesh, [](Vertex& v, const float* p) {
        v.tangent = {p[0], p[1], p[2], p[3]};
    });

    std::vector<uint32_t> triangles = readTriangles(where, primitive.mode, primitive.indices, vertexCount);
    if (!mBudget.take(uint64_t(triangles.size()) * sizeof(uint32_t))) return budgetError(where);
    mesh.indices = std::move(triangles);
    sanitize(where, hasNormals, hasTangents, mesh);
    if (mesh.indices.empty()) {
        warn(where, "has no drawable triangles; primitive skipped");
        return std::optional<ModelPrimitive>{};
    }
    mesh.computeBounds();
    return std::optional<ModelPrimitive>(std::move(result));
}

std::vector<uint32_t> GltfMeshBuilder::readTriangles(const std::string& where, int mode, int indicesAccessor,
                                                     size_t vertexCount) {
    std::vector<uint32_t> source;
    if (indicesAccessor >= 0) {
        source = readAccessorIndices(mModel, indicesAccessor);
    } else {
        source.resize(vertexCount);
        std::iota(source.begin(), source.end(), 0u);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (const size_t extra = source.size() % 3; extra != 0) {
            warn(where, "vertex/index count " + std::to_string(source.size()) +
                            " is not a multiple of 3; the last " + std::to_string(extra) + " are ignored");
            source.resize(source.size() - extra);
        }
        return source;
    }
    std::vector<uint32_t> triangles;
    if (source.size() < 3) return triangles;
    triangles.reserve((source.size() - 2) * 3);
    for (size_t i = 0; i + 2 < source.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // glTF: triangle i is {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]}, keeping the winding.
            triangles.insert(triangles.end(), {source[i], source[i + 1 + i % 2], source[i + 2 - i % 2]});
        } else {
            triangles.insert(triangles.end(), {source[i + 1], source[i + 2], source[0]});
        }
    }
    return triangles;
}

void GltfMeshBuilder::sanitize(const std::string& where, bool hasNormals, bool hasTangents, MeshData& mesh) {
    if (const size_t dropped = dropNonFiniteTriangles(mesh)) {
        warn(where, std::to_string(dropped) + " triangle(s) with non-finite POSITION values dropped");
    }
    if (mesh.indices.empty()) return;
    if (!hasNormals) {
        generateNormals(mesh);
    } else {
        const NormalRepair repair = repairNormals(mesh);
        if (repair.regenerated != 0) {
            warn(where, std::to_string(repair.regenerated) +
                            " NORMAL value(s) non-finite or zero length; regenerated from the geometry");
        }
        if (repair.renormalized != 0) {
            warn(where, std::to_string(repair.renormalized) + " NORMAL value(s) not unit length; renormalized");
        }
    }
    if (const size_t fixed = repairUvs(mesh)) {
        warn(where, std::to_string(fixed) + " non-finite TEXCOORD_0 value(s) replaced by 0");
    }
    // Also without UVs: generateTangents then gives tangents perpendicular to the normals, which
    // the default (1, 0, 0, 1) is not.
    if (!hasTangents) {
        generateTangents(mesh);
    } else if (const size_t fixed = repairTangents(mesh)) {
        warn(where, std::to_string(fixed) + " TANGENT value(s) invalid; repaired");
    }
    if (const size_t replaced = replaceNonFinite(mesh)) {
        warn(where,
             std::to_string(replaced) + " generated normal/tangent value(s) overflowed; replaced by defaults");
    }
}

Error GltfMeshBuilder::budgetError(const std::string& where) const {
    return Error{mFileName + ": " + where + ": mesh data exceeds the load budget of " +
                 std::to_string(mBudget.limit()) + " bytes (maxTotalBytes)"};
}

void GltfMeshBuilder::warn(const std::string& where, const std::string& what) {
    mWarnings.push_back(mFileName + ": " + where + ": " + what);
}

} // namespace penumbra
