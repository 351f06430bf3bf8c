// SPDX-License-Identifier: MIT
#pragma once
#include "assets/LoadBudget.h"
#include "penumbra/core/Image.h"

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
class TinyGLTF;
struct Image;
} // namespace tinygltf

namespace penumbra {

// tinygltf's image callback for one load: every image goes through decodeImage8 (magic numbers
// and dimension caps before stb), and images stored in a bufferView are bounds-checked first.
// A failed decode is a warning (the image stays missing); a bufferView out of range is an error.
class GltfImageDecoder {
public:
    // `model` is the tinygltf::Model being loaded: its buffers and bufferViews are complete when
    // tinygltf parses images. All references must outlive this object.
    GltfImageDecoder(const tinygltf::Model& model, const std::string& fileName, LoadBudget& budget);

    // Installs the callback; `loader` must not be used after this object is destroyed.
    void install(tinygltf::TinyGLTF& loader);
    // Decoded pixels per glTF image index; nullopt where the image could not be decoded.
    std::vector<std::optional<Image8>>& images() { return mImages; }
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    static bool loadImageData(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width,
                              int height, const unsigned char* bytes, int size, void* self);
    bool decode(const tinygltf::Image& image, int index, std::string& err, const unsigned char* bytes, int size);

    const tinygltf::Model& mModel;
    const std::string& mFileName;
    LoadBudget& mBudget;
    std::vector<std::optional<Image8>> mImages;
    std::vector<std::string> mWarnings;
};

} // namespace penumbra
