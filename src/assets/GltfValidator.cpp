// SPDX-License-Identifier: MIT
#include "assets/GltfValidator.h"

#include "assets/GltfAccessors.h"
#include "assets/GltfExtensions.h"
#include "assets/GltfMeshBuilder.h"
#include "assets/GltfValues.h"

#include <tiny_gltf.h>

namespace penumbra {
namespace {

std::string indexed(const std::string& array, int64_t index) { return array + "[" + std::to_string(index) + "]"; }

std::string typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "type " + std::to_string(type);
    }
}

std::string componentName(int componentType, bool normalized) {
    std::string name;
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: name = "byte"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: name = "unsigned byte"; break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: name = "short"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: name = "unsigned short"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: name = "unsigned int"; break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    default: return "componentType " + std::to_string(componentType);
    }
    return normalized ? "normalized " + name : name;
}

// "" when the accessor's type suits the attribute, else what was expected.
std::string expectedLayout(const std::string& semantic, const tinygltf::Accessor& accessor) {
    const bool isFloat = accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (semantic == "POSITION" || semantic == "NORMAL") {
        return accessor.type == TINYGLTF_TYPE_VEC3 && isFloat ? "" : "VEC3 float";
    }
    if (semantic == "TANGENT") return accessor.type == TINYGLTF_TYPE_VEC4 && isFloat ? "" : "VEC4 float";
    if (semantic == "TEXCOORD_0") {
        const bool normalizedInteger =
            accessor.normalized && (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                    accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        return accessor.type == TINYGLTF_TYPE_VEC2 && (isFloat || normalizedInteger)
                   ? ""
                   : "VEC2 float, normalized unsigned byte or normalized unsigned short";
    }
    return "";
}

bool isReadAttribute(const std::string& semantic) {
    return semantic == "POSITION" || semantic == "NORMAL" || semantic == "TANGENT" || semantic == "TEXCOORD_0";
}

} // namespace

GltfValidator::GltfValidator(const tinygltf::Model& model, const std::string& fileName)
    : mModel(model), mFileName(fileName) {}

Status GltfValidator::run() {
    if (Status status = checkExtensions(); !status) return status;
    if (Status status = checkTextures(); !status) return status;
    if (Status status = checkMaterials(); !status) return status;
    bool morphTargets = false;
    for (size_t m = 0; m < mModel.meshes.size(); ++m) {
        for (size_t p = 0; p < mModel.meshes[m].primitives.size(); ++p) {
            if (Status status = checkPrimitive(m, p); !status) return status;
            morphTargets = morphTargets || !mModel.meshes[m].primitives[p].targets.empty();
        }
    }
    if (morphTargets) warn("morph targets are not supported; meshes keep their base shape");
    if (!mModel.skins.empty()) warn("skins are not supported; skinned meshes keep their bind pose");
    if (!mModel.animations.empty()) warn(std::to_string(mModel.animations.size()) + " animation(s) ignored");
    warnAboutUnreadViews();
    return Status::success();
}

Status GltfValidator::checkExtensions() {
    if (std::string name = firstUnsupportedRequiredExtension(mModel.extensionsRequired); !name.empty()) {
        return error("extensionsRequired", "extension " + name + " is required but not supported");
    }
    for (const std::string& name : mModel.extensionsRequired) {
        if (isGltfShadingOnlyExtension(name)) {
            warn("required extension " + name +
                 " is not supported; it only affects shading, so default materials are used");
        }
    }
    std::string ignored;
    for (const std::string& name : mModel.extensionsUsed) {
        if (isGltfInterpretedExtension(name) || isGltfShadingOnlyExtension(name)) continue;
        ignored += (ignored.empty() ? "" : ", ") + name;
    }
    if (!ignored.empty()) warn("optional extension(s) ignored: " + ignored);
    return Status::success();
}

Status GltfValidator::checkPrimitive(size_t meshIndex, size_t primitiveIndex) {
    const tinygltf::Primitive& primitive = mModel.meshes[meshIndex].primitives[primitiveIndex];
    const std::string where =
        "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(primitiveIndex) + "]";
    if (primitive.material < -1 || primitive.material >= int(mModel.materials.size())) {
        return error(where, "material " + std::to_string(primitive.material) + " does not exist (" +
                                std::to_string(mModel.materials.size()) + " materials)");
    }
    // Primitives of other modes are skipped by the mesh builder, so their data is never read.
    if (!isBuiltPrimitiveMode(primitive.mode)) return Status::success();

    const tinygltf::Accessor* position = nullptr;
    for (const auto& [semantic, index] : primitive.attributes) {
        if (index < 0 || size_t(index) >= mModel.accessors.size()) {
            return error(where, "attribute " + semantic + " uses " + indexed("accessors", index) +
                                    ", which does not exist");
        }
        if (semantic == "POSITION") position = &mModel.accessors[size_t(index)];
    }
    for (const auto& [semantic, index] : primitive.attributes) {
        if (!isReadAttribute(semantic)) continue;
        if (Status status = checkAttribute(semantic + " of " + where, semantic, index); !status) return status;
    }
    if (position == nullptr) return Status::success(); // skipped with a warning by the builder
    for (const auto& [semantic, index] : primitive.attributes) {
        const tinygltf::Accessor& accessor = mModel.accessors[size_t(index)];
        if (accessor.count != position->count) {
            return error(indexed("accessors", index) + " (" + semantic + " of " + where + ")",
                         "count " + std::to_string(accessor.count) + " differs from the POSITION count " +
                             std::to_string(position->count));
        }
    }
    if (primitive.indices >= 0) return checkIndices("indices of " + where, primitive.indices, position->count);
    return Status::success();
}

Status GltfValidator::checkAttribute(const std::string& use, const std::string& semantic, int index) {
    const tinygltf::Accessor& accessor = mModel.accessors[size_t(index)];
    const std::string where = indexed("accessors", index) + " (" + use + ")";
    const std::string expected = expectedLayout(semantic, accessor);
    if (!expected.empty()) {
        return error(where, typeName(accessor.type) + " " +
                                componentName(accessor.componentType, accessor.normalized) +
                                " is not allowed, expected " + expected);
    }
    if (std::string problem = accessorProblem(mModel, index); !problem.empty()) return error(where, problem);
    return Status::success();
}

Status GltfValidator::checkIndices(const std::string& use, int index, uint64_t vertexCount) {
    if (size_t(index) >= mModel.accessors.size()) {
        return error(use, indexed("accessors", index) + " does not exist");
    }
    const tinygltf::Accessor& accessor = mModel.accessors[size_t(index)];
    const std::string where = indexed("accessors", index) + " (" + use + ")";
    const bool unsignedInteger = accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                 accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                 accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (accessor.type != TINYGLTF_TYPE_SCALAR || !unsignedInteger) {
        return error(where, typeName(accessor.type) + " " +
                                componentName(accessor.componentType, accessor.normalized) +
                                " is not allowed, expected SCALAR unsigned byte, short or int");
    }
    if (std::string problem = accessorProblem(mModel, index); !problem.empty()) return error(where, problem);
    const std::vector<uint32_t> indices = readAccessorIndices(mModel, index);
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertexCount) {
            return error(where, "index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                                    " >= vertex count " + std::to_string(vertexCount));
        }
    }
    return Status::success();
}

Status GltfValidator::checkTextures() {
    for (size_t t = 0; t < mModel.textures.size(); ++t) {
        const tinygltf::Texture& texture = mModel.textures[t];
        if (texture.source < -1 || texture.source >= int(mModel.images.size())) {
            return error(indexed("textures", int64_t(t)), "source " + std::to_string(texture.source) +
                                                              " does not exist (" +
                                                              std::to_string(mModel.images.size()) + " images)");
        }
    }
    return Status::success();
}

Status GltfValidator::checkMaterials() {
    for (size_t m = 0; m < mModel.materials.size(); ++m) {
        const tinygltf::Material& material = mModel.materials[m];
        const std::string where = indexed("materials", int64_t(m));
        const auto& pbr = material.pbrMetallicRoughness;
        const std::pair<std::string, const tinygltf::TextureInfo*> infos[] = {
            {".pbrMetallicRoughness.baseColorTexture", &pbr.baseColorTexture},
            {".pbrMetallicRoughness.metallicRoughnessTexture", &pbr.metallicRoughnessTexture},
            {".emissiveTexture", &material.emissiveTexture},
        };
        for (const auto& [name, info] : infos) {
            if (Status status = checkTextureRef(where + name, info->index, info->texCoord); !status) return status;
        }
        const tinygltf::NormalTextureInfo& normal = material.normalTexture;
        if (Status status = checkTextureRef(where + ".normalTexture", normal.index, normal.texCoord); !status) {
            return status;
        }
        auto specGloss = material.extensions.find("KHR_materials_pbrSpecularGlossiness");
        const tinygltf::Value* diffuse =
            specGloss == material.extensions.end() ? nullptr : gltfMember(specGloss->second, "diffuseTexture");
        if (diffuse != nullptr) {
            const int index = gltfInt(gltfMember(*diffuse, "index")).value_or(-2);
            const int texCoord = gltfInt(gltfMember(*diffuse, "texCoord")).value_or(0);
            const std::string name = where + ".extensions.KHR_materials_pbrSpecularGlossiness.diffuseTexture";
            if (Status status = checkTextureRef(name, index, texCoord); !status) return status;
        }
    }
    return Status::success();
}

Status GltfValidator::checkTextureRef(const std::string& where, int texture, int texCoord) {
    if (texture < -1 || texture >= int(mModel.textures.size())) {
        return error(where, "index " + std::to_string(texture) + " does not exist (" +
                                std::to_string(mModel.textures.size()) + " textures)");
    }
    if (texture >= 0 && texCoord != 0) {
        warn(where + " uses TEXCOORD_" + std::to_string(texCoord) +
             ", which is not loaded; TEXCOORD_0 is used instead");
    }
    return Status::success();
}

void GltfValidator::warnAboutUnreadViews() {
    // Any view the builders read has been checked above (or by the image decoder), so a broken
    // view that is left can only belong to data that is not loaded.
    for (size_t v = 0; v < mModel.bufferViews.size(); ++v) {
        if (std::string problem = bufferViewProblem(mModel, int(v)); !problem.empty()) {
            warn(problem + "; nothing loaded reads it");
        }
    }
}

Error GltfValidator::error(const std::string& where, const std::string& what) const {
    return Error{mFileName + ": " + where + ": " + what};
}

void GltfValidator::warn(const std::string& what) { mWarnings.push_back(mFileName + ": " + what); }

} // namespace penumbra
