// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "penumbra/core/ModelData.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tinygltf {
class Model;
struct Material;
} // namespace tinygltf

namespace penumbra {

// Converts glTF materials (same indices) and the textures they use. A texture is one decoded
// image in one colour space; an image used as both sRGB and linear becomes two textures.
class GltfMaterialBuilder {
public:
    // `images`: decoded pixels per glTF image index (moved out as textures are made). All
    // references must outlive this object.
    GltfMaterialBuilder(const tinygltf::Model& model, const std::string& fileName,
                        std::vector<std::optional<Image8>>& images);

    // Precondition: GltfValidator::run() succeeded. Fills model.materials and model.textures.
    void build(Model& model);
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    ModelMaterial convert(size_t index, std::vector<ModelTexture>& textures);
    void applySpecularGlossiness(const tinygltf::Material& source, const std::string& where,
                                 ModelMaterial& material, std::vector<ModelTexture>& textures);
    int textureFor(int gltfTexture, bool srgb, const std::string& where, std::vector<ModelTexture>& textures);
    void warn(const std::string& where, const std::string& what);

    const tinygltf::Model& mModel;
    const std::string& mFileName;
    std::vector<std::optional<Image8>>& mImages;
    std::map<std::pair<int, bool>, int> mTextureOf; // (image, srgb) -> texture index
    std::map<int, int> mFirstTextureOf;             // image -> texture holding its pixels
    std::vector<std::string> mWarnings;
};

} // namespace penumbra
