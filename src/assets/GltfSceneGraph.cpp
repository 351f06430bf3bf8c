// SPDX-License-Identifier: MIT
#include "assets/GltfSceneGraph.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace penumbra {
namespace {

constexpr double kProjectiveTolerance = 1e-6;
constexpr double kOrthogonalTolerance = 1e-3;
constexpr size_t kMaxCycleNodesShown = 8;

std::string nodeName(int index) { return "nodes[" + std::to_string(index) + "]"; }

struct Trs {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

bool finiteValues(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(),
                       [](double v) { return std::isfinite(v) && std::abs(v) < 3.0e38; });
}

// Column-major glTF matrix -> TRS; nullopt for projective, sheared or zero-scale matrices.
std::optional<Trs> decompose(const std::vector<double>& m) {
    if (m.size() != 16 || !finiteValues(m)) return std::nullopt;
    if (std::abs(m[3]) > kProjectiveTolerance || std::abs(m[7]) > kProjectiveTolerance ||
        std::abs(m[11]) > kProjectiveTolerance || std::abs(m[15] - 1.0) > kProjectiveTolerance) {
        return std::nullopt;
    }
    glm::dvec3 columns[3] = {{m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}};
    glm::dvec3 scale(glm::length(columns[0]), glm::length(columns[1]), glm::length(columns[2]));
    if (std::min({scale.x, scale.y, scale.z}) < 1e-12 || std::max({scale.x, scale.y, scale.z}) > 3.0e38) {
        return std::nullopt;
    }
    // A mirroring matrix keeps a proper rotation by moving the reflection into scale.x.
    if (glm::dot(columns[0], glm::cross(columns[1], columns[2])) < 0.0) scale.x = -scale.x;
    const glm::dmat3 rotation(columns[0] / scale.x, columns[1] / scale.y, columns[2] / scale.z);
    if (std::abs(glm::dot(rotation[0], rotation[1])) > kOrthogonalTolerance ||
        std::abs(glm::dot(rotation[0], rotation[2])) > kOrthogonalTolerance ||
        std::abs(glm::dot(rotation[1], rotation[2])) > kOrthogonalTolerance) {
        return std::nullopt;
    }
    Trs trs;
    trs.translation = glm::vec3(m[12], m[13], m[14]);
    trs.rotation = glm::normalize(glm::quat(glm::quat_cast(rotation)));
    trs.scale = glm::vec3(scale);
    return trs;
}

} // namespace

GltfSceneGraph::GltfSceneGraph(const tinygltf::Model& model, const std::string& fileName,
                               const GltfLoadOptions& options)
    : mModel(model), mFileName(fileName), mOptions(options) {}

Result<std::vector<ModelNode>> GltfSceneGraph::build() {
    if (mModel.nodes.size() > mOptions.maxNodes) {
        return error(std::to_string(mModel.nodes.size()) + " nodes exceed maxNodes " +
                     std::to_string(mOptions.maxNodes));
    }
    std::vector<int> parents;
    if (Status status = linkParents(parents); !status) return status.error();
    if (Status status = checkReachable(parents); !status) return status.error();
    Result<std::vector<int>> roots = sceneRoots(parents);
    if (!roots) return roots.error();

    std::vector<ModelNode> nodes;
    std::vector<std::pair<int, int>> stack; // (glTF node, output parent)
    for (auto root = roots->rbegin(); root != roots->rend(); ++root) stack.emplace_back(*root, -1);
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        const int outIndex = int(nodes.size());
        nodes.push_back(convert(index));
        nodes.back().parent = parent;
        const std::vector<int>& children = mModel.nodes[size_t(index)].children;
        for (auto child = children.rbegin(); child != children.rend(); ++child) {
            stack.emplace_back(*child, outIndex);
        }
    }
    return nodes;
}

Status GltfSceneGraph::linkParents(std::vector<int>& parents) const {
    const int count = int(mModel.nodes.size());
    parents.assign(size_t(count), -1);
    for (int i = 0; i < count; ++i) {
        const tinygltf::Node& node = mModel.nodes[size_t(i)];
        if (node.mesh < -1 || node.mesh >= int(mModel.meshes.size())) {
            return error(nodeName(i) + ".mesh = " + std::to_string(node.mesh) + " does not exist (" +
                         std::to_string(mModel.meshes.size()) + " meshes)");
        }
        for (size_t k = 0; k < node.children.size(); ++k) {
            const int child = node.children[k];
            const std::string where = nodeName(i) + ".children[" + std::to_string(k) + "]";
            if (child < 0 || child >= count) {
                return error(where + " = " + std::to_string(child) + " does not exist");
            }
            if (child == i) return error(where + ": the node lists itself as a child (node cycle)");
            const int other = parents[size_t(child)];
            if (other == i) return error(where + ": " + nodeName(child) + " is listed twice");
            if (other != -1) {
                return error(nodeName(child) + " has two parents: " + nodeName(other) + " and " + nodeName(i));
            }
            parents[size_t(child)] = i;
        }
    }
    return Status::success();
}

Status GltfSceneGraph::checkReachable(const std::vector<int>& parents) const {
    // With at most one parent per node, a node that no root reaches lies on or below a cycle.
    std::vector<bool> reached(parents.size(), false);
    std::vector<std::pair<int, uint32_t>> stack; // (node, depth)
    for (size_t i = 0; i < parents.size(); ++i) {
        if (parents[i] == -1) stack.emplace_back(int(i), 1u);
    }
    while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        reached[size_t(index)] = true;
        if (depth > mOptions.maxDepth) {
            return error(nodeName(index) + " is at depth " + std::to_string(depth) + ", deeper than maxDepth " +
                         std::to_string(mOptions.maxDepth));
        }
        for (int child : mModel.nodes[size_t(index)].children) stack.emplace_back(child, depth + 1);
    }
    auto unreached = std::find(reached.begin(), reached.end(), false);
    if (unreached == reached.end()) return Status::success();

    std::vector<int> chain; // child -> parent -> ... until a node repeats
    std::vector<bool> seen(parents.size(), false);
    int node = int(unreached - reached.begin());
    while (!seen[size_t(node)]) {
        seen[size_t(node)] = true;
        chain.push_back(node);
        node = parents[size_t(node)];
    }
    std::vector<int> cycle(std::find(chain.begin(), chain.end(), node), chain.end());
    std::reverse(cycle.begin(), cycle.end()); // parent -> child order
    std::string text;
    for (size_t k = 0; k < cycle.size() && k < kMaxCycleNodesShown; ++k) text += nodeName(cycle[k]) + " -> ";
    text += cycle.size() > kMaxCycleNodesShown ? "... -> " + nodeName(cycle.front()) : nodeName(cycle.front());
    return error("node cycle (parent -> child): " + text);
}

Result<std::vector<int>> GltfSceneGraph::sceneRoots(const std::vector<int>& parents) {
    std::vector<int> roots;
    if (mModel.scenes.empty()) {
        for (size_t i = 0; i < parents.size(); ++i) {
            if (parents[i] == -1) roots.push_back(int(i));
        }
        return roots;
    }
    const int sceneIndex = mModel.defaultScene == -1 ? 0 : mModel.defaultScene;
    if (sceneIndex < 0 || size_t(sceneIndex) >= mModel.scenes.size()) {
        return error("scene = " + std::to_string(sceneIndex) + " does not exist (" +
                     std::to_string(mModel.scenes.size()) + " scenes)");
    }
    const std::vector<int>& listed = mModel.scenes[size_t(sceneIndex)].nodes;
    std::vector<bool> taken(parents.size(), false);
    for (size_t k = 0; k < listed.size(); ++k) {
        const int node = listed[k];
        const std::string where = "scenes[" + std::to_string(sceneIndex) + "].nodes[" + std::to_string(k) + "]";
        if (node < 0 || size_t(node) >= parents.size()) {
            return error(where + " = " + std::to_string(node) + " does not exist");
        }
        if (parents[size_t(node)] != -1) {
            return error(where + ": " + nodeName(node) + " is not a root node (it is a child of " +
                         nodeName(parents[size_t(node)]) + ")");
        }
        if (taken[size_t(node)]) {
            warn(where + ": " + nodeName(node) + " is listed twice; shown once");
            continue;
        }
        taken[size_t(node)] = true;
        roots.push_back(node);
    }
    return roots;
}

ModelNode GltfSceneGraph::convert(int index) {
    const tinygltf::Node& source = mModel.nodes[size_t(index)];
    const std::string where = nodeName(index);
    ModelNode node;
    node.name = source.name;
    node.mesh = source.mesh;
    if (!source.matrix.empty()) {
        std::optional<Trs> trs = decompose(source.matrix);
        if (!trs) {
            warn(where + ": matrix is not a finite translation-rotation-scale; identity is used");
            return node;
        }
        node.translation = trs->translation;
        node.rotation = trs->rotation;
        node.scale = trs->scale;
        return node;
    }
    const std::vector<double>& t = source.translation;
    if (t.size() == 3 && finiteValues(t)) {
        node.translation = glm::vec3(t[0], t[1], t[2]);
    } else if (!t.empty()) {
        warn(where + ": translation is not 3 finite numbers; ignored");
    }
    const std::vector<double>& r = source.rotation;
    const double length =
        r.size() == 4 && finiteValues(r) ? std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]) : 0.0;
    if (length > 1e-6 && std::isfinite(length)) {
        node.rotation =
            glm::quat(float(r[3] / length), float(r[0] / length), float(r[1] / length), float(r[2] / length));
    } else if (!r.empty()) {
        warn(where + ": rotation is not a finite non-zero quaternion; ignored");
    }
    const std::vector<double>& s = source.scale;
    if (s.size() == 3 && finiteValues(s)) {
        node.scale = glm::vec3(s[0], s[1], s[2]);
    } else if (!s.empty()) {
        warn(where + ": scale is not 3 finite numbers; ignored");
    }
    return node;
}

void GltfSceneGraph::warn(const std::string& what) { mWarnings.push_back(mFileName + ": " + what); }

Error GltfSceneGraph::error(const std::string& what) const { return Error{mFileName + ": " + what}; }

} // namespace penumbra
