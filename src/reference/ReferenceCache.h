// SPDX-License-Identifier: MIT
#pragma once
// Path-traced references kept on disk so benches trace each one once. A reference is found by a
// hash of everything that decides its pixels: the scene (geometry, materials, lights, camera),
// the image size, samples per pixel, depth, roulette, seed, jitter, ray offset, a caller-given
// key for the sky function (which cannot be hashed), the environment map's hash and the tracer's
// format version. Thread count and tile size are left out: they do not change the image.
#include "penumbra/core/Result.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceScene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace penumbra {

class ReferenceCache {
public:
    // Bump when the tracer's output for the same inputs changes.
    static constexpr uint32_t kTracerVersion = 1;

    // `folder` is created on the first store().
    explicit ReferenceCache(std::string folder) : mFolder(std::move(folder)) {}

    // `skyKey` names options.sky's function (0 when it is empty, so scene.ambient is the sky).
    static uint64_t key(const ReferenceScene& scene, const PathTracerOptions& options, uint64_t skyKey);

    std::string pathOf(uint64_t key) const;
    // nullopt when there is no entry, or it is truncated or not one of ours.
    std::optional<PathTracedImage> load(uint64_t key) const;
    Status store(uint64_t key, const PathTracedImage& image) const;

    // The cached reference, or a fresh trace that is then stored (*fromCache says which). A store
    // failure is returned as an error; the trace is lost with it.
    Result<PathTracedImage> trace(const ReferenceScene& scene, const PathTracerOptions& options, uint64_t skyKey,
                                  bool* fromCache = nullptr) const;

private:
    std::string mFolder;
};

} // namespace penumbra
