// SPDX-License-Identifier: MIT
#include "assets/GltfImageDecoder.h"

#include "assets/GltfAccessors.h"

#include <tiny_gltf.h>

#include <utility>

namespace penumbra {

GltfImageDecoder::GltfImageDecoder(const tinygltf::Model& model, const std::string& fileName, LoadBudget& budget)
    : mModel(model), mFileName(fileName), mBudget(budget) {}

void GltfImageDecoder::install(tinygltf::TinyGLTF& loader) {
    loader.SetImageLoader(&GltfImageDecoder::loadImageData, this);
}

bool GltfImageDecoder::loadImageData(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                                     const unsigned char* bytes, int size, void* self) {
    std::string problem;
    bool ok = false;
    try {
        ok = image != nullptr && static_cast<GltfImageDecoder*>(self)->decode(*image, index, problem, bytes, size);
    } catch (...) {
        problem = "out of memory decoding images[" + std::to_string(index) + "]";
        ok = false;
    }
    if (!ok && err) *err += problem;
    return ok;
}

bool GltfImageDecoder::decode(const tinygltf::Image& image, int index, std::string& err,
                              const unsigned char* bytes, int size) {
    const std::string where = "images[" + std::to_string(index) + "]";
    if (index < 0) {
        err = mFileName + ": " + where + ": invalid image index";
        return false;
    }
    if (size_t(index) >= mImages.size()) mImages.resize(size_t(index) + 1);

    const uint8_t* data = bytes;
    size_t length = size > 0 ? size_t(size) : 0;
    if (image.bufferView >= 0) {
        // tinygltf 2.7.0 passes &buffer.data[view.byteOffset] without a range check (fixed
        // upstream in PR #512), so the pointer it gives is not trusted: it is recomputed here.
        std::string problem = bufferViewProblem(mModel, image.bufferView);
        if (!problem.empty()) {
            err = mFileName + ": " + where + ": " + problem;
            return false;
        }
        const tinygltf::BufferView& view = mModel.bufferViews[size_t(image.bufferView)];
        data = mModel.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
        length = view.byteLength;
    }

    std::string label = where;
    if (!image.name.empty()) {
        label += " (" + image.name + ")";
    } else if (!image.uri.empty()) {
        label += " (" + image.uri + ")";
    }
    Result<Image8> decoded = decodeImage8(data, length, label);
    if (!decoded) {
        mWarnings.push_back(mFileName + ": " + decoded.error().message + "; the image is left out");
        return true;
    }
    if (!mBudget.take(decoded->rgba.size())) {
        err = mFileName + ": " + where + ": decoded pixels exceed the load budget of " +
              std::to_string(mBudget.limit()) + " bytes (maxTotalBytes)";
        return false;
    }
    mImages[size_t(index)] = std::move(*decoded);
    return true;
}

} // namespace penumbra
