// SPDX-License-Identifier: MIT
#pragma once
#include "assets/GltfLoader.h"
#include "penumbra/core/ModelData.h"
#include "penumbra/core/Result.h"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
class Node;
} // namespace tinygltf

namespace penumbra {

// Validates the glTF node hierarchy and flattens the displayed scene (scene `scene`, else 0,
// else every root node when the file has no scenes) into parent-before-child ModelNodes.
class GltfSceneGraph {
public:
    // All references must outlive this object.
    GltfSceneGraph(const tinygltf::Model& model, const std::string& fileName, const GltfLoadOptions& options);

    // Fails on: more than maxNodes nodes, dangling child/mesh/scene indices, a node with two
    // parents, cycles, depth above maxDepth, a scene listing a non-root node. Iterative, so
    // hostile depth cannot overflow the stack.
    Result<std::vector<ModelNode>> build();
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    Status linkParents(std::vector<int>& parents) const;
    Status checkReachable(const std::vector<int>& parents) const;
    Result<std::vector<int>> sceneRoots(const std::vector<int>& parents);
    ModelNode convert(int index);
    void warn(const std::string& what);
    Error error(const std::string& what) const;

    const tinygltf::Model& mModel;
    const std::string& mFileName;
    const GltfLoadOptions& mOptions;
    std::vector<std::string> mWarnings;
};

} // namespace penumbra
