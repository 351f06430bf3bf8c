// SPDX-License-Identifier: MIT
#include "assets/GltfLoader.h"

#include "assets/GltfContainer.h"
#include "assets/GltfExtensions.h"
#include "assets/GltfFileAccess.h"
#include "assets/GltfImageDecoder.h"
#include "assets/GltfMaterialBuilder.h"
#include "assets/GltfMeshBuilder.h"
#include "assets/GltfSceneGraph.h"
#include "assets/GltfValidator.h"
#include "assets/GltfVersion.h"
#include "assets/LoadBudget.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <sstream>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kMaxJsonNesting = 128;
constexpr size_t kMaxWarnings = 200;

// tinygltf reports several problems as newline-separated lines.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) {
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
        if (!line.empty()) result.push_back(line);
    }
    return result;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

Result<tinygltf::Model> parse(const std::vector<uint8_t>& bytes, const std::string& fileName,
                              GltfFileAccess& files, LoadBudget& budget, std::vector<std::string>& warnings,
                              std::vector<std::optional<Image8>>& images) {
    const bool binary = isGlb(bytes.data(), bytes.size());
    if (binary) {
        if (Status status = checkGlbContainer(bytes.data(), bytes.size(), fileName); !status) {
            return status.error();
        }
    }
    if (bytes.size() > std::numeric_limits<uint32_t>::max()) return Error{fileName + ": larger than 4 GiB"};
    const JsonText json = gltfJsonText(bytes.data(), bytes.size());
    if (std::optional<size_t> at = excessiveJsonNesting(json, kMaxJsonNesting)) {
        return Error{fileName + ": JSON nested deeper than " + std::to_string(kMaxJsonNesting) +
                     " levels (at byte " + std::to_string(*at) + " of the JSON)"};
    }
    if (Status status = checkGltfVersion(json, fileName); !status) return status.error();

    tinygltf::Model gltf;
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(files.callbacks());
    GltfImageDecoder decoder(gltf, fileName, budget);
    decoder.install(loader);
    std::string err;
    std::string warn;
    bool ok = false;
    try {
        const auto size = unsigned(bytes.size());
        ok = binary ? loader.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), size, files.baseDir())
                    : loader.LoadASCIIFromString(&gltf, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                 size, files.baseDir());
    } catch (const std::exception& e) {
        ok = false;
        err += std::string("\nthe glTF parser failed: ") + e.what();
    } catch (...) {
        ok = false;
        err += "\nthe glTF parser failed with an unknown exception";
    }
    if (!ok) {
        // tinygltf reads extensionsRequired before it fails on data such an extension
        // replaces (e.g. Draco accessors without bufferViews): name the real cause first.
        std::string message = fileName + ":";
        if (std::string name = firstUnsupportedRequiredExtension(gltf.extensionsRequired); !name.empty()) {
            message +=
                " extensionsRequired: extension " + name + " is required but not supported; the parser reported:";
        }
        for (const std::string& line : lines(err)) message += " " + line + ";";
        for (const std::string& refusal : files.refusals()) message += " " + refusal + ";";
        if (message.back() == ':') message += " not a valid glTF file";
        if (message.back() == ';') message.pop_back();
        return Error{message};
    }
    for (const std::string& line : lines(warn)) warnings.push_back(fileName + ": " + line);
    for (const std::string& refusal : files.refusals()) warnings.push_back(fileName + ": " + refusal);
    append(warnings, decoder.warnings());
    images = std::move(decoder.images());
    return gltf;
}

void computeWorldBounds(Model& model, const std::string& fileName) {
    std::vector<glm::mat4> world(model.nodes.size());
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        const ModelNode& node = model.nodes[i];
        const glm::mat4 local = glm::translate(glm::mat4(1.0f), node.translation) * glm::mat4_cast(node.rotation) *
                                glm::scale(glm::mat4(1.0f), node.scale);
        world[i] = node.parent >= 0 ? world[size_t(node.parent)] * local : local;
        if (node.mesh < 0) continue;
        for (const ModelPrimitive& primitive : model.meshes[size_t(node.mesh)].primitives) {
            if (primitive.mesh.vertices.empty()) continue;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 p((corner & 1) ? primitive.mesh.boundsMax.x : primitive.mesh.boundsMin.x,
                                  (corner & 2) ? primitive.mesh.boundsMax.y : primitive.mesh.boundsMin.y,
                                  (corner & 4) ? primitive.mesh.boundsMax.z : primitive.mesh.boundsMin.z);
                const glm::vec3 q(world[i] * glm::vec4(p, 1.0f));
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
                any = true;
            }
        }
    }
    const bool finite = std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z);
    if (any && !finite) {
        model.warnings.push_back(fileName + ": world bounds overflow the float range; reported as empty");
    }
    model.boundsMin = any && finite ? lo : glm::vec3(0.0f);
    model.boundsMax = any && finite ? hi : glm::vec3(0.0f);
}

Result<Model> load(const std::string& path, const GltfLoadOptions& options, const std::string& fileName) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(fs::path(path), ec), ec);
    if (ec || canonical.empty()) return Error{fileName + ": cannot resolve path '" + path + "': " + ec.message()};
    LoadBudget budget(options.maxTotalBytes);
    GltfFileAccess files(canonical.parent_path(), options, budget);
    Result<std::vector<uint8_t>> bytes = files.readFile(canonical.string(), fileName);
    if (!bytes) return bytes.error();

    Model model;
    std::vector<std::optional<Image8>> images;
    Result<tinygltf::Model> gltf = parse(*bytes, fileName, files, budget, model.warnings, images);
    if (!gltf) return gltf.error();
    bytes->clear();
    bytes->shrink_to_fit();

    GltfValidator validator(*gltf, fileName);
    if (Status status = validator.run(); !status) return status.error();
    append(model.warnings, validator.warnings());
    GltfSceneGraph graph(*gltf, fileName, options);
    Result<std::vector<ModelNode>> nodes = graph.build();
    if (!nodes) return nodes.error();
    model.nodes = std::move(*nodes);
    append(model.warnings, graph.warnings());

    GltfMeshBuilder meshBuilder(*gltf, fileName, budget);
    for (size_t m = 0; m < gltf->meshes.size(); ++m) {
        Result<ModelMesh> mesh = meshBuilder.build(m);
        if (!mesh) return mesh.error();
        model.meshes.push_back(std::move(*mesh));
    }
    append(model.warnings, meshBuilder.warnings());
    GltfMaterialBuilder materialBuilder(*gltf, fileName, images);
    materialBuilder.build(model);
    append(model.warnings, materialBuilder.warnings());
    computeWorldBounds(model, fileName);

    if (model.warnings.size() > kMaxWarnings) {
        const size_t hidden = model.warnings.size() - kMaxWarnings;
        model.warnings.resize(kMaxWarnings);
        model.warnings.push_back(fileName + ": " + std::to_string(hidden) + " more warning(s) not shown");
    }
    return model;
}

} // namespace

Result<Model> loadGltf(const std::string& path, const GltfLoadOptions& options) {
    std::string fileName = "glTF file";
    try {
        fileName = fs::path(path).filename().string();
        if (fileName.empty()) fileName = path;
        return load(path, options, fileName);
    } catch (const std::exception& e) {
        return Error{fileName + ": loading failed: " + e.what()};
    } catch (...) {
        return Error{fileName + ": loading failed with an unknown exception"};
    }
}

} // namespace penumbra
