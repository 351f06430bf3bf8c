// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace penumbra {

// Checks a parsed glTF before anything is built from it: required extensions, every byte range
// the mesh builder will read (overflow-checked), attribute and index types, vertex counts,
// index values, and material/texture references. Node hierarchy checks live in GltfSceneGraph.
class GltfValidator {
public:
    // Both references must outlive this object.
    GltfValidator(const tinygltf::Model& model, const std::string& fileName);

    // The first problem found, naming the file and the object, e.g. "Box.glb: accessors[3]
    // (NORMAL of meshes[0].primitives[0]): byte range 0..1200 exceeds bufferViews[1] length 960".
    Status run();
    // Non-fatal findings, each prefixed with the file name.
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    Status checkExtensions();
    Status checkPrimitive(size_t meshIndex, size_t primitiveIndex);
    Status checkAttribute(const std::string& use, const std::string& semantic, int accessor);
    Status checkIndices(const std::string& use, int accessor, uint64_t vertexCount);
    Status checkMaterials();
    Status checkTextureRef(const std::string& where, int texture, int texCoord);
    Status checkTextures();
    void warnAboutUnreadViews();
    Error error(const std::string& where, const std::string& what) const;
    void warn(const std::string& what);

    const tinygltf::Model& mModel;
    const std::string& mFileName;
    std::vector<std::string> mWarnings;
};

} // namespace penumbra
