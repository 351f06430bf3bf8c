// SPDX-License-Identifier: MIT
#pragma once
#include "app/ReferenceRequest.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceScene.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace penumbra {

// Traces a snapshot of a scene in the background, progressively: batches of a few samples per
// pixel, each with a seed of its own, folded into one mean and standard error after each batch,
// so the image can be shown while it converges and the caller never waits. The result for a
// given scene, options and target does not depend on the batch timing or the thread count.
class ReferenceTrace {
public:
    ReferenceTrace() = default;
    ~ReferenceTrace(); // cancels and joins
    ReferenceTrace(const ReferenceTrace&) = delete;
    ReferenceTrace& operator=(const ReferenceTrace&) = delete;

    // Runs on the trace's thread before the first batch (e.g. building the sky's table, seconds);
    // a failure ends the trace with its message.
    using Prepare = std::function<Status(PathTracerOptions& options)>;
    // Starts tracing (a trace under way is cancelled first). `options.samplesPerPixel` is ignored:
    // the batches add up to `targetSamples`.
    void start(ReferenceScene scene, PathTracerOptions options, uint32_t targetSamples, Prepare prepare = {});
    // Stops after the batch under way (what was accumulated stays) and waits for the thread.
    void cancel();
    // Cancels and forgets the image.
    void clear();
    ReferenceProgress progress() const;
    // Changes whenever the accumulated image does; 0 before the first batch.
    uint64_t version() const;
    // The accumulated mean and standard error (empty before the first batch).
    PathTracedImage image() const;

    // Samples per pixel of batch `index` (0-based) on the way to `target`: 2 first for a quick
    // look, then 4 each, the last one what is left.
    static uint32_t batchSamples(uint32_t index, uint32_t done, uint32_t target);

private:
    void run(ReferenceScene scene, PathTracerOptions options, uint32_t target, Prepare prepare);

    mutable std::mutex mMutex;
    std::thread mThread;
    std::atomic<bool> mCancel{false};
    ReferenceProgress mProgress;
    PathTracedImage mImage;
    uint64_t mVersion = 0;
};

} // namespace penumbra
