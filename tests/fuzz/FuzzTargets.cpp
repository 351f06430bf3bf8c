// SPDX-License-Identifier: MIT
#include "FuzzTargets.h"

#include "app/SettingsBinding.h"
#include "assets/GltfLoader.h"
#include "penumbra/core/Image.h"
#include "penumbra/core/ParameterRegistry.h"
#include "scene/SceneFile.h"
#include "scene/SceneSettings.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

namespace penumbra::fuzz {
namespace {

namespace fs = std::filesystem;

// The process's scratch folder; created on first use, removed (with its files) at exit.
class Scratch {
public:
    static Scratch& instance() {
        static Scratch scratch;
        return scratch;
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    ~Scratch() {
        std::error_code ec;
        if (!mFolder.empty()) fs::remove_all(mFolder, ec);
    }

    const std::string& problem() const { return mProblem; }
    std::string path(const std::string& name) const { return (mFolder / name).string(); }

    // "" on success, else why the file could not be written.
    std::string write(const std::string& name, const uint8_t* data, size_t size) const {
        const std::string target = path(name);
        const int fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (fd < 0) return target + ": " + std::strerror(errno);
        size_t done = 0;
        while (done < size) {
            const ssize_t n = ::write(fd, data + done, size - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            done += size_t(n);
        }
        ::close(fd);
        return done == size ? std::string() : target + ": short write";
    }

private:
    Scratch() {
        std::error_code ec;
        const fs::path base = fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0
                                  ? fs::path("/dev/shm")
                                  : fs::temp_directory_path(ec);
        removeStale(base);
        mFolder = base / (std::string(kPrefix) + std::to_string(::getpid()));
        fs::remove_all(mFolder, ec);
        if (::mkdir(mFolder.c_str(), 0700) != 0) {
            mProblem = "cannot create the scratch folder " + mFolder.string() + ": " + std::strerror(errno);
            mFolder.clear();
            return;
        }
        const std::vector<uint8_t> triangle = triangleBin();
        mProblem = write("triangle.bin", triangle.data(), triangle.size());
        Image8 image{2, 2, std::vector<uint8_t>(16, 200)};
        if (Status s = writePng(path("image.png"), image); !s && mProblem.empty()) mProblem = s.error().message;
    }

    static constexpr const char* kPrefix = "penumbra-fuzz-";

    // A crashing input ends the process before any destructor runs (libFuzzer's minimisation
    // crashes it on purpose, thousands of times), so folders of processes that are gone are
    // removed here. The process id in the name tells which those are.
    static void removeStale(const fs::path& base) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(base, ec)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(kPrefix, 0) != 0) continue;
            const std::string digits = name.substr(std::strlen(kPrefix));
            if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
            const long pid = std::strtol(digits.c_str(), nullptr, 10);
            if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
        }
    }

    // Positions (0,0,0) (1,0,0) (0,1,0) at bytes 0..36, uint16 indices 0 1 2 (+ padding) at 36..44.
    static std::vector<uint8_t> triangleBin() {
        const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const uint16_t indices[4] = {0, 1, 2, 0};
        std::vector<uint8_t> bytes(sizeof(positions) + sizeof(indices));
        std::memcpy(bytes.data(), positions, sizeof(positions));
        std::memcpy(bytes.data() + sizeof(positions), indices, sizeof(indices));
        return bytes;
    }

    fs::path mFolder;
    std::string mProblem;
};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool unit(const glm::vec3& v) { return std::abs(glm::length(v) - 1.0f) <= 1e-3f; }

std::string primitiveProblem(const ModelPrimitive& primitive, size_t materialCount) {
    const MeshData& mesh = primitive.mesh;
    if (mesh.indices.size() % 3 != 0) return "index count not a multiple of 3";
    for (uint32_t index : mesh.indices) {
        if (index >= mesh.vertices.size()) return "index " + std::to_string(index) + " out of range";
    }
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 tangent(v.tangent);
        if (!finite(v.position) || !finite(v.normal) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y) ||
            !finite(tangent) || !std::isfinite(v.tangent.w)) {
            return "non-finite vertex data";
        }
        if (!unit(v.normal) || !unit(tangent) || std::abs(v.tangent.w) != 1.0f) return "normal or tangent not unit";
    }
    if (primitive.material < -1 || primitive.material >= int(materialCount)) return "material index out of range";
    return {};
}

// "" when `model` keeps the promises of ModelData.h, else the first broken one.
std::string modelProblem(const Model& model) {
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            std::string problem = primitiveProblem(model.meshes[m].primitives[p], model.materials.size());
            if (!problem.empty()) return "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]: " + problem;
        }
    }
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        const ModelNode& node = model.nodes[i];
        if (node.parent < -1 || node.parent >= int(i)) return "nodes[" + std::to_string(i) + "]: parent not earlier";
        if (node.mesh < -1 || node.mesh >= int(model.meshes.size())) return "nodes[" + std::to_string(i) + "]: mesh index";
    }
    for (const ModelMaterial& material : model.materials) {
        for (int texture : {material.baseColorTexture, material.metallicRoughnessTexture, material.normalTexture,
                            material.emissiveTexture}) {
            if (texture < -1 || texture >= int(model.textures.size())) return "material texture index out of range";
        }
    }
    for (const ModelTexture& texture : model.textures) {
        const Image8& image = texture.image;
        if (image.width == 0 || image.height == 0 || image.rgba.size() != size_t(image.width) * image.height * 4) {
            return "texture '" + texture.name + "': pixel count does not match its size";
        }
    }
    if (!finite(model.boundsMin) || !finite(model.boundsMax)) return "bounds not finite";
    if (glm::any(glm::greaterThan(model.boundsMin, model.boundsMax))) return "bounds min > max";
    return {};
}

// The engine's limits, with the load budget lowered so that a load the engine allows cannot by
// itself exceed libFuzzer's 2 GiB RSS limit (under AddressSanitizer) and be reported as a leak/OOM.
GltfLoadOptions fuzzGltfOptions() {
    GltfLoadOptions options;
    options.maxFileBytes = uint64_t(64) << 20;
    options.maxTotalBytes = uint64_t(512) << 20;
    return options;
}

FuzzOutcome loadModelFile(const std::string& name, const uint8_t* data, size_t size) {
    FuzzOutcome outcome;
    const Scratch& scratch = Scratch::instance();
    if (!scratch.problem().empty()) return {false, {}, "harness: " + scratch.problem()};
    if (std::string why = scratch.write(name, data, size); !why.empty()) return {false, {}, "harness: " + why};
    Result<Model> model = loadGltf(scratch.path(name), fuzzGltfOptions());
    if (!model) {
        outcome.error = model.error().message;
        if (outcome.error.empty()) outcome.broken = "loadGltf refused the file with an empty message";
        return outcome;
    }
    outcome.accepted = true;
    if (std::string problem = modelProblem(*model); !problem.empty()) outcome.broken = "loadGltf returned " + problem;
    return outcome;
}

std::vector<std::string> parameterValues(const ParameterRegistry& registry) {
    std::vector<std::string> values;
    for (const Param& param : registry.params()) values.push_back(registry.get(param.key).value_or("<missing>"));
    return values;
}

// Checks the serializeScene() contract of SceneFile.h on a scene parseScene() accepted.
std::string roundTripProblem(const SceneDescription& scene) {
    const std::string text = serializeScene(scene);
    if (text.empty()) return "serializeScene returned an empty string";
    Result<SceneDescription> again = parseScene(text, "serialized.json");
    if (!again) return "parseScene refused what serializeScene wrote: " + again.error().message;
    if (again->name != scene.name || again->settings != scene.settings || !(again->camera == scene.camera) ||
        again->materials != scene.materials || again->entities.size() != scene.entities.size()) {
        return "parseScene(serializeScene(scene)) differs from the scene";
    }
    if (serializeScene(*again) != text) return "serializeScene(parseScene(serializeScene(scene))) differs";
    return {};
}

FuzzOutcome sceneOutcome(const uint8_t* data, size_t size) {
    FuzzOutcome outcome;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Result<SceneDescription> scene = parseScene(text, "input.json");
    if (!scene) {
        outcome.error = scene.error().message;
        if (outcome.error.empty()) outcome.broken = "parseScene refused the scene with an empty message";
        return outcome;
    }
    RenderSettings render;
    CameraSettings camera;
    ParameterRegistry registry;
    bindSettings(registry, render, camera);
    const std::vector<std::string> before = parameterValues(registry);
    if (Status applied = applySceneSettings(*scene, registry, "input.json"); !applied) {
        outcome.error = applied.error().message;
        if (parameterValues(registry) != before) outcome.broken = "applySceneSettings failed but changed parameters";
    } else {
        outcome.accepted = true;
    }
    if (outcome.broken.empty()) outcome.broken = roundTripProblem(*scene);
    return outcome;
}

template <class Body>
FuzzOutcome guarded(const char* what, Body body) {
    try {
        return body();
    } catch (const std::exception& e) {
        return {false, {}, std::string(what) + " threw: " + e.what()};
    } catch (...) {
        return {false, {}, std::string(what) + " threw a non-std exception"};
    }
}

} // namespace

FuzzOutcome fuzzGltf(const uint8_t* data, size_t size) {
    return guarded("loadGltf", [&] { return loadModelFile("input.gltf", data, size); });
}

FuzzOutcome fuzzGlb(const uint8_t* data, size_t size) {
    return guarded("loadGltf", [&] { return loadModelFile("input.glb", data, size); });
}

FuzzOutcome fuzzImage(const uint8_t* data, size_t size) {
    return guarded("decodeImage8", [&] {
        FuzzOutcome outcome;
        Result<Image8> image = decodeImage8(data, size, "input");
        if (!image) {
            outcome.error = image.error().message;
            if (outcome.error.empty()) outcome.broken = "decodeImage8 refused the image with an empty message";
            return outcome;
        }
        outcome.accepted = true;
        const uint64_t pixels = uint64_t(image->width) * image->height;
        if (image->width == 0 || image->height == 0 || image->width > kMaxImageSide ||
            image->height > kMaxImageSide || pixels > kMaxImagePixels) {
            outcome.broken = "decodeImage8 returned an image outside the limits";
        } else if (image->rgba.size() != pixels * 4) {
            outcome.broken = "decodeImage8 returned a pixel count that does not match its size";
        }
        return outcome;
    });
}

FuzzOutcome fuzzScene(const uint8_t* data, size_t size) {
    return guarded("parseScene", [&] { return sceneOutcome(data, size); });
}

int runFuzzInput(FuzzTarget target, const uint8_t* data, size_t size) {
    const FuzzOutcome outcome = target(data, size);
    if (!outcome.broken.empty()) {
        std::fprintf(stderr, "penumbra fuzz: broken promise: %s\n", outcome.broken.c_str());
        std::abort();
    }
    return 0;
}

} // namespace penumbra::fuzz
