// SPDX-License-Identifier: MIT
#include "assets/GltfMaterialBuilder.h"

#include "assets/GltfValues.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

bool allFinite(const std::vector<double>& values, size_t expected) {
    if (values.size() != expected) return false;
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Clamped in double first: converting an out-of-range double to float is undefined.
float clampedFloat(double value, double lo, double hi, float fallback) {
    return std::isfinite(value) ? float(std::clamp(value, lo, hi)) : fallback;
}

float unitFactor(double value, float fallback) { return clampedFloat(value, 0.0, 1.0, fallback); }

constexpr double kMaxFactor = 1.0e15; // factor * emissiveStrength stays a finite float

std::optional<glm::vec4> vec4Of(const tinygltf::Value* value) {
    if (value == nullptr || !value->IsArray() || value->ArrayLen() != 4) return std::nullopt;
    glm::vec4 result;
    for (int i = 0; i < 4; ++i) {
        std::optional<double> component = gltfNumber(&value->Get(i));
        if (!component) return std::nullopt;
        result[i] = unitFactor(*component, 1.0f);
    }
    return result;
}

} // namespace

GltfMaterialBuilder::GltfMaterialBuilder(const tinygltf::Model& model, const std::string& fileName,
                                         std::vector<std::optional<Image8>>& images)
    : mModel(model), mFileName(fileName), mImages(images) {}

void GltfMaterialBuilder::build(Model& model) {
    model.materials.reserve(mModel.materials.size());
    for (size_t m = 0; m < mModel.materials.size(); ++m) model.materials.push_back(convert(m, model.textures));
}

ModelMaterial GltfMaterialBuilder::convert(size_t index, std::vector<ModelTexture>& textures) {
    const tinygltf::Material& source = mModel.materials[index];
    const std::string where = "materials[" + std::to_string(index) + "]";
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    ModelMaterial material;
    material.name = source.name;

    if (allFinite(pbr.baseColorFactor, 4)) {
        for (int i = 0; i < 4; ++i) material.baseColorFactor[i] = unitFactor(pbr.baseColorFactor[size_t(i)], 1.0f);
    } else {
        warn(where, "baseColorFactor is not 4 finite numbers; white is used");
    }
    material.metallicFactor = unitFactor(pbr.metallicFactor, 1.0f);
    material.roughnessFactor = unitFactor(pbr.roughnessFactor, 1.0f);
    material.baseColorTexture =
        textureFor(pbr.baseColorTexture.index, true, where + ".baseColorTexture", textures);
    material.metallicRoughnessTexture =
        textureFor(pbr.metallicRoughnessTexture.index, false, where + ".metallicRoughnessTexture", textures);
    material.normalTexture = textureFor(source.normalTexture.index, false, where + ".normalTexture", textures);
    material.normalScale = clampedFloat(source.normalTexture.scale, -kMaxFactor, kMaxFactor, 1.0f);
    material.occlusionTexture =
        textureFor(source.occlusionTexture.index, false, where + ".occlusionTexture", textures);
    material.occlusionStrength = unitFactor(source.occlusionTexture.strength, 1.0f);

    if (allFinite(source.emissiveFactor, 3)) {
        for (int i = 0; i < 3; ++i) {
            material.emissiveFactor[i] = clampedFloat(source.emissiveFactor[size_t(i)], 0.0, kMaxFactor, 0.0f);
        }
    } else if (!source.emissiveFactor.empty()) {
        warn(where, "emissiveFactor is not 3 finite numbers; black is used");
    }
    auto strength = source.extensions.find("KHR_materials_emissive_strength");
    if (strength != source.extensions.end()) {
        std::optional<double> value = gltfNumber(gltfMember(strength->second, "emissiveStrength"));
        if (value && *value >= 0.0) material.emissiveFactor *= clampedFloat(*value, 0.0, kMaxFactor, 1.0f);
    }
    material.emissiveTexture =
        textureFor(source.emissiveTexture.index, true, where + ".emissiveTexture", textures);

    if (source.alphaMode == "MASK") {
        material.alphaMode = AlphaMode::Mask;
    } else if (source.alphaMode == "BLEND") {
        material.alphaMode = AlphaMode::Blend;
    } else if (source.alphaMode != "OPAQUE") {
        warn(where, "alphaMode '" + source.alphaMode + "' is not OPAQUE, MASK or BLEND; OPAQUE is used");
    }
    material.alphaCutoff = clampedFloat(source.alphaCutoff, 0.0, kMaxFactor, 0.5f);
    material.doubleSided = source.doubleSided;
    applySpecularGlossiness(source, where, material, textures);
    return material;
}

void GltfMaterialBuilder::applySpecularGlossiness(const tinygltf::Material& source, const std::string& where,
                                                  ModelMaterial& material, std::vector<ModelTexture>& textures) {
    auto extension = source.extensions.find("KHR_materials_pbrSpecularGlossiness");
    if (extension == source.extensions.end()) return;
    // Exporters write a metallic-roughness fallback next to the extension; it is the better
    // approximation whenever it carries a texture.
    if (source.pbrMetallicRoughness.baseColorTexture.index >= 0) {
        warn(where, "KHR_materials_pbrSpecularGlossiness ignored in favour of its metallic-roughness fallback");
        return;
    }
    const tinygltf::Value& values = extension->second;
    if (std::optional<glm::vec4> diffuse = vec4Of(gltfMember(values, "diffuseFactor"))) {
        material.baseColorFactor = *diffuse;
    }
    if (const tinygltf::Value* texture = gltfMember(values, "diffuseTexture")) {
        const int index = gltfInt(gltfMember(*texture, "index")).value_or(-1);
        material.baseColorTexture = textureFor(index, true, where + ".diffuseTexture", textures);
    }
    const double glossiness = gltfNumber(gltfMember(values, "glossinessFactor")).value_or(1.0);
    material.metallicFactor = 0.0f;
    material.roughnessFactor = unitFactor(1.0 - glossiness, 0.0f);
    material.metallicRoughnessTexture = -1;
    warn(where,
         "KHR_materials_pbrSpecularGlossiness approximated as metallic-roughness (diffuse, 1 - glossiness)");
}

int GltfMaterialBuilder::textureFor(int gltfTexture, bool srgb, const std::string& where,
                                    std::vector<ModelTexture>& textures) {
    if (gltfTexture < 0) return -1;
    const tinygltf::Texture& texture = mModel.textures[size_t(gltfTexture)];
    const int image = texture.source;
    if (image < 0) {
        warn(where, "textures[" + std::to_string(gltfTexture) + "] has no image in a supported format; left out");
        return -1;
    }
    if (auto known = mTextureOf.find({image, srgb}); known != mTextureOf.end()) return known->second;

    ModelTexture result;
    result.srgb = srgb;
    const tinygltf::Image& source = mModel.images[size_t(image)];
    result.name = !source.name.empty()  ? source.name
                  : !source.uri.empty() ? source.uri
                                        : "images[" + std::to_string(image) + "]";
    if (auto first = mFirstTextureOf.find(image); first != mFirstTextureOf.end()) {
        result.image = textures[size_t(first->second)].image;
    } else if (size_t(image) < mImages.size() && mImages[size_t(image)]) {
        result.image = std::move(*mImages[size_t(image)]);
        mImages[size_t(image)].reset();
    } else {
        warn(where,
             "images[" + std::to_string(image) + "] ('" + result.name + "') was not loaded; texture left out");
        mTextureOf[{image, srgb}] = -1;
        return -1;
    }
    const int index = int(textures.size());
    textures.push_back(std::move(result));
    mTextureOf[{image, srgb}] = index;
    mFirstTextureOf.emplace(image, index);
    return index;
}

void GltfMaterialBuilder::warn(const std::string& where, const std::string& what) {
    mWarnings.push_back(mFileName + ": " + where + ": " + what);
}

} // namespace penumbra
