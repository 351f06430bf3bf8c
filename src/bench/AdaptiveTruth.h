// SPDX-License-Identifier: MIT
#pragma once
#include "reference/ImageMetrics.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceCache.h"

#include <cstdint>
#include <functional>

namespace penumbra {

// The noise rule: a reference scores an image only while its RMS standard error is under this
// fraction of the RMS error it measures (noise adds in quadrature, so it moves the score by
// under 0.5 %).
constexpr double kNoiseRule = 0.1;

// Median over `mask` of the per-pixel standard error of luminance (alpha of
// PathTracedImage::standardError): unlike the RMS, it is not ruled by a few pixels where rare
// paths of high value landed, so it falls as 1/sqrt(N) from few samples on. 0 on an empty mask.
double medianLuminanceNoise(const ImageF& standardError, const metrics::PixelMask& mask);

// RMS over `mask` of the binomial standard error sqrt(v (1 - v) / samples) of a visibility
// image whose red channel is the share v of `samples` independent rays that were unblocked
// (PathTracer::sunVisibility).
double visibilityNoiseRms(const ImageF& visibility, uint32_t samples, const metrics::PixelMask& mask);

// Where an AdaptiveTruth keeps its batches on disk (the cache must outlive it): each batch's key
// is that of `scene` (the one its tracer was made from) and the options, with the batch's seed
// and samples.
struct TruthCache {
    const ReferenceCache* cache = nullptr;
    const ReferenceScene* scene = nullptr; // read in the constructor only
};

// A path-traced truth traced in batches (each with a seed of its own, folded into one mean and
// standard error as ReferenceTrace does) until it meets the noise rule for the error it is asked
// to measure, or until a cap on samples per pixel. The tracer must outlive it.
class AdaptiveTruth {
public:
    AdaptiveTruth() = default;
    // Traces `initialSamples` per pixel now; refine() never goes past `maxSamples`. With a cache,
    // each batch is read from it when an earlier run traced it, else traced and stored.
    AdaptiveTruth(const PathTracer& tracer, PathTracerOptions options, uint32_t initialSamples, uint32_t maxSamples,
                  TruthCache cache = {});

    // The error the truth measures, recomputed from its current image after each batch.
    using ErrorOf = std::function<double(const PathTracedImage& truth)>;
    struct Score {
        double error = 0.0;    // ErrorOf at the final image
        double noise = 0.0;    // RMS standard error of luminance over the mask
        uint32_t samples = 0;  // samples per pixel of the final image
        bool noiseOk = false;  // noise < kNoiseRule * error
        double ratio() const { return error > 0.0 ? noise / error : 0.0; }
    };
    // Traces more (the samples the 1/sqrt(N) law says the rule needs, with 20 % to spare, at
    // least doubling each step) until noise < kNoiseRule * error over `mask` or the cap is hit.
    Score refine(const ErrorOf& error, const metrics::PixelMask& mask);

    const PathTracedImage& image() const { return mImage; }
    uint32_t samples() const { return mSamples; }
    double traceSeconds() const { return mSeconds; }
    uint32_t batches() const { return mBatches; }
    uint32_t cachedBatches() const { return mCachedBatches; } // read from the cache, not traced
    double noiseRms(const metrics::PixelMask& mask) const;

private:
    void trace(uint32_t samples);

    const PathTracer* mTracer = nullptr;
    PathTracerOptions mOptions;
    const ReferenceCache* mCache = nullptr;
    uint64_t mSceneKey = 0; // ReferenceCache::key of the scene and options, batches mixed in
    uint32_t mMax = 0, mSamples = 0, mBatches = 0, mCachedBatches = 0;
    std::vector<double> mSum, mVar; // samples x mean; samples^2 x variance of the batch mean
    PathTracedImage mImage;
    double mSeconds = 0.0;
};

} // namespace penumbra
