// SPDX-License-Identifier: MIT
#include "reference/ReferenceCache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <type_traits>
#include <vector>

namespace penumbra {
namespace {

constexpr char kMagic[8] = {'P', 'N', 'B', 'R', 'R', 'E', 'F', '1'};

// FNV-1a over the fields one at a time, so struct padding never enters the hash.
class Hasher {
public:
    template <class T>
    void add(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        for (unsigned char b : bytes) mHash = (mHash ^ b) * 0x100000001B3ull;
    }
    template <int N>
    void add(glm::vec<N, float> v) {
        for (int i = 0; i < N; ++i) add(v[i]);
    }
    void add(const glm::mat4& m) {
        for (int c = 0; c < 4; ++c) add(m[c]);
    }
    void add(const ReferenceMaterial& m) {
        add(m.albedo);
        for (float f : {m.specular, m.shininess, m.emissive, m.metallic, m.roughness}) add(f);
        add(uint32_t(m.model));
        for (float f : {m.opacity, m.alphaCutoff, m.normalScale}) add(f);
        add(uint32_t(m.alpha));
        add(m.emissiveColor);
        for (const auto* t : {&m.baseColorTexture, &m.normalTexture, &m.metallicRoughnessTexture, &m.emissiveTexture})
            add(*t ? (*t)->contentHash() : uint64_t(0));
    }
    uint64_t value() const { return mHash; }

private:
    uint64_t mHash = 0xCBF29CE484222325ull;
};

struct Header {
    uint32_t width = 0, height = 0;
    uint64_t rays = 0, invalidSamples = 0;
};

} // namespace

uint64_t ReferenceCache::key(const ReferenceScene& scene, const PathTracerOptions& options, uint64_t skyKey) {
    Hasher h;
    h.add(kTracerVersion);
    h.add(uint64_t(scene.meshes.size()));
    for (const ReferenceMesh& m : scene.meshes) {
        h.add(uint64_t(m.mesh.vertices.size()));
        for (const Vertex& v : m.mesh.vertices) {
            h.add(v.position);
            h.add(v.normal);
            h.add(v.uv);
            h.add(v.tangent);
        }
        h.add(uint64_t(m.mesh.indices.size()));
        for (uint32_t i : m.mesh.indices) h.add(i);
        h.add(m.world);
        h.add(m.material);
        h.add(m.castShadows);
    }
    h.add(uint64_t(scene.spheres.size()));
    for (const ReferenceSphere& s : scene.spheres) {
        h.add(s.centre);
        h.add(s.radius);
        h.add(s.material);
        h.add(s.castShadows);
    }
    h.add(uint64_t(scene.planes.size()));
    for (const ReferencePlane& p : scene.planes) {
        h.add(p.height);
        h.add(p.material);
        h.add(p.castShadows);
    }
    h.add(scene.sun.toSun);
    h.add(scene.sun.color);
    h.add(scene.sun.intensity);
    h.add(scene.sun.angularDiameterDeg);
    h.add(scene.ambient);
    h.add(uint64_t(scene.pointLights.size()));
    for (const PointLight& p : scene.pointLights) {
        h.add(p.position);
        h.add(p.color);
        h.add(p.intensity);
        h.add(p.range);
    }
    h.add(uint64_t(scene.spotLights.size()));
    for (const SpotLight& s : scene.spotLights) {
        h.add(s.position);
        h.add(s.direction);
        h.add(s.color);
        h.add(s.intensity);
        h.add(s.range);
        h.add(s.cosInner);
        h.add(s.cosOuter);
    }
    h.add(scene.view);
    h.add(scene.proj);
    for (uint32_t v : {options.width, options.height, options.samplesPerPixel, options.maxDepth, options.rouletteDepth})
        h.add(v);
    h.add(options.seed);
    h.add(options.jitter);
    h.add(options.rayOffsetScale);
    h.add(bool(options.sky));
    h.add(skyKey);
    h.add(options.environment ? options.environment->hash() : uint64_t(0));
    return h.value();
}

std::string ReferenceCache::pathOf(uint64_t key) const {
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.pref", static_cast<unsigned long long>(key));
    return (std::filesystem::path(mFolder) / name).string();
}

std::optional<PathTracedImage> ReferenceCache::load(uint64_t key) const {
    std::ifstream in(pathOf(key), std::ios::binary);
    if (!in) return std::nullopt;
    char magic[sizeof(kMagic)] = {};
    Header header;
    uint64_t storedKey = 0;
    in.read(magic, sizeof(magic));
    in.read(reinterpret_cast<char*>(&storedKey), sizeof(storedKey));
    in.read(reinterpret_cast<char*>(&header), sizeof(header));
    if (!in || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 || storedKey != key) return std::nullopt;
    if (header.width == 0 || header.height == 0 || header.width > kMaxImageSide || header.height > kMaxImageSide)
        return std::nullopt;
    PathTracedImage image;
    image.rays = header.rays;
    image.invalidSamples = header.invalidSamples;
    for (ImageF* part : {&image.mean, &image.standardError}) {
        part->width = header.width;
        part->height = header.height;
        part->rgba.resize(size_t(header.width) * header.height * 4);
        in.read(reinterpret_cast<char*>(part->rgba.data()), std::streamsize(part->rgba.size() * sizeof(float)));
    }
    if (!in || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
    return image;
}

Status ReferenceCache::store(uint64_t key, const PathTracedImage& image) const {
    const std::string path = pathOf(key);
    const size_t floats = size_t(image.mean.width) * image.mean.height * 4;
    if (image.mean.width == 0 || image.mean.height == 0 || image.mean.rgba.size() != floats ||
        image.standardError.width != image.mean.width || image.standardError.height != image.mean.height ||
        image.standardError.rgba.size() != floats)
        return Error{path + ": the image is empty or its mean and standard error do not match"};
    std::error_code ec;
    std::filesystem::create_directories(mFolder, ec);
    if (ec) return Error{path + ": cannot create its folder: " + ec.message()};
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        const Header header{image.mean.width, image.mean.height, image.rays, image.invalidSamples};
        out.write(kMagic, sizeof(kMagic));
        out.write(reinterpret_cast<const char*>(&key), sizeof(key));
        out.write(reinterpret_cast<const char*>(&header), sizeof(header));
        for (const ImageF* part : {&image.mean, &image.standardError})
            out.write(reinterpret_cast<const char*>(part->rgba.data()), std::streamsize(floats * sizeof(float)));
        out.close();
        if (!out) {
            std::filesystem::remove(temporary, ec);
            return Error{path + ": writing failed"};
        }
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(temporary, ec);
        return Error{path + ": cannot rename the temporary file over it: " + reason};
    }
    return Status::success();
}

Result<PathTracedImage> ReferenceCache::trace(const ReferenceScene& scene, const PathTracerOptions& options,
                                              uint64_t skyKey, bool* fromCache) const {
    const uint64_t k = key(scene, options, skyKey);
    if (std::optional<PathTracedImage> cached = load(k)) {
        if (fromCache) *fromCache = true;
        return std::move(*cached);
    }
    if (fromCache) *fromCache = false;
    Result<std::unique_ptr<PathTracer>> tracer = PathTracer::create(scene, options.threads);
    if (!tracer) return tracer.error();
    PathTracedImage image = (*tracer)->render(options);
    if (Status stored = store(k, image); !stored) return stored.error();
    return image;
}

} // namespace penumbra
