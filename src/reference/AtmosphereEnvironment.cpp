// SPDX-License-Identifier: MIT
#include "reference/AtmosphereEnvironment.h"

#include "reference/AtmosphereReference.h"
#include "reference/EnvironmentMap.h"
#include "reference/ReferenceCache.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstring>

namespace penumbra {
namespace {

constexpr uint32_t kTableVersion = 1; // bump when the table's values change for the same inputs

class Fnv {
public:
    template <class T>
    void add(const T& value) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        for (unsigned char b : bytes) mHash = (mHash ^ b) * 0x100000001B3ull;
    }
    void add(glm::dvec3 v) {
        for (int i = 0; i < 3; ++i) add(v[i]);
    }
    uint64_t value() const { return mHash; }

private:
    uint64_t mHash = 0xCBF29CE484222325ull;
};

// fn(x, y) for every texel of a width x height table, rows spread over `threads`.
template <class Fn>
std::vector<glm::vec3> eachTexel(uint32_t width, uint32_t height, uint32_t threads, Fn&& fn) {
    std::vector<glm::vec3> out(size_t(width) * height);
    tbb::task_arena arena(threads ? int(threads) : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint32_t>(0, height, 1), [&](const tbb::blocked_range<uint32_t>& r) {
            for (uint32_t y = r.begin(); y != r.end(); ++y)
                for (uint32_t x = 0; x < width; ++x) out[size_t(y) * width + x] = fn(x, y);
        });
    });
    return out;
}

} // namespace

uint64_t atmosphereTableKey(const AtmosphereParams& p, double altitude, glm::dvec3 toSun,
                            const AtmosphereTableOptions& o) {
    Fnv h;
    h.add(kTableVersion);
    for (double v : {p.bottomRadius, p.topRadius, p.rayleighScaleHeight, p.mieScattering, p.mieExtinction,
                     p.mieScaleHeight, p.mieAnisotropy, p.ozoneCenterAltitude, p.ozoneHalfWidth, altitude})
        h.add(v);
    for (glm::dvec3 v : {p.rayleighScattering, p.ozoneAbsorption, p.groundAlbedo, glm::normalize(toSun)}) h.add(v);
    for (uint32_t v : {o.width, o.height, o.multipleWidth, o.multipleHeight, o.stepsPerSegment, o.samples}) h.add(v);
    h.add(o.seed);
    return h.value();
}

Result<std::vector<glm::vec3>> atmosphereTable(const AtmosphereParams& params, double altitude, glm::dvec3 toSun,
                                               const AtmosphereTableOptions& o) {
    AtmosphereOptions single;
    single.stepsPerSegment = o.stepsPerSegment;
    AtmosphereOptions multiple = single;
    multiple.samples = o.samples;
    multiple.minScatteringOrder = 2;
    multiple.seed = o.seed;
    auto singleReference = AtmosphereReference::create(params, single);
    if (!singleReference) return singleReference.error();
    auto multipleReference = AtmosphereReference::create(params, multiple);
    if (!multipleReference) return multipleReference.error();
    const glm::dvec3 position = positionAtAltitude(params, altitude);
    const glm::dvec3 sun = glm::normalize(toSun);
    const uint32_t w = std::max(o.width, 1u), h = std::max(o.height, 1u);
    const uint32_t mw = std::max(o.multipleWidth, 1u), mh = std::max(o.multipleHeight, 1u);

    const EnvironmentMap higher(mw, mh, eachTexel(mw, mh, o.threads, [&](uint32_t x, uint32_t y) {
        const glm::dvec3 d(EnvironmentMap::texelDirection(x, y, mw, mh));
        return glm::vec3(multipleReference->skyLuminance(position, d, sun, uint64_t(y) * mw + x));
    }));
    return eachTexel(w, h, o.threads, [&](uint32_t x, uint32_t y) {
        const glm::vec3 d = EnvironmentMap::texelDirection(x, y, w, h);
        return glm::vec3(singleReference->singleScattering(position, glm::dvec3(d), sun)) + higher.radiance(d);
    });
}

Result<std::vector<glm::vec3>> cachedAtmosphereTable(const ReferenceCache* cache, const AtmosphereParams& params,
                                                     double altitude, glm::dvec3 toSun,
                                                     const AtmosphereTableOptions& o, bool* fromCache) {
    if (fromCache) *fromCache = false;
    const uint32_t w = std::max(o.width, 1u), h = std::max(o.height, 1u);
    const uint64_t key = atmosphereTableKey(params, altitude, toSun, o);
    if (cache) {
        if (std::optional<PathTracedImage> stored = cache->load(key);
            stored && stored->mean.width == w && stored->mean.height == h) {
            std::vector<glm::vec3> table(size_t(w) * h);
            for (size_t i = 0; i < table.size(); ++i)
                table[i] = {stored->mean.rgba[i * 4], stored->mean.rgba[i * 4 + 1], stored->mean.rgba[i * 4 + 2]};
            if (fromCache) *fromCache = true;
            return table;
        }
    }
    Result<std::vector<glm::vec3>> table = atmosphereTable(params, altitude, toSun, o);
    if (!table || !cache) return table;
    PathTracedImage image;
    for (ImageF* part : {&image.mean, &image.standardError}) *part = ImageF{w, h, std::vector<float>(size_t(w) * h * 4, 0.0f)};
    for (size_t i = 0; i < table->size(); ++i) {
        const glm::vec3 v = (*table)[i];
        image.mean.rgba[i * 4] = v.r;
        image.mean.rgba[i * 4 + 1] = v.g;
        image.mean.rgba[i * 4 + 2] = v.b;
        image.mean.rgba[i * 4 + 3] = 1.0f;
    }
    if (Status s = cache->store(key, image); !s) return s.error();
    return table;
}

} // namespace penumbra
