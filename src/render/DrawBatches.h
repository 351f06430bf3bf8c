// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderContext.h"
#include "penumbra/render/SceneView.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra {

// Appends per-instance world matrices to a frame slot's mapped instance buffer (instance.glsl).
class InstanceWriter {
public:
    InstanceWriter(glm::mat4* data, uint32_t capacity) : mData(data), mCapacity(capacity) {}
    // False when the buffer is full (nothing is written).
    bool write(const glm::mat4& world, uint32_t& index) {
        if (mUsed >= mCapacity) return false;
        mData[mUsed] = world;
        index = mUsed++;
        return true;
    }
    uint32_t used() const { return mUsed; }

private:
    glm::mat4* mData;
    uint32_t mCapacity;
    uint32_t mUsed = 0;
};

// What draws of equal keys share: the same mesh, material (or whatever else the pass binds per
// draw) and pipeline variant. An item that is not mergeable is always a draw of its own.
struct BatchKey {
    uint32_t mesh = 0;
    uint32_t material = 0;
    uint32_t variant = 0;
    bool mergeable = true;
    bool operator==(const BatchKey& o) const {
        return mesh == o.mesh && material == o.material && variant == o.variant && mergeable == o.mergeable;
    }
};

// One instanced draw: `item` stands for the batch (its mesh and material), instances
// firstInstance .. firstInstance + count - 1 of the frame's instance buffer hold the worlds.
struct DrawBatch {
    const DrawItem* item = nullptr;
    uint32_t firstInstance = 0;
    uint32_t count = 0;
};

// Where a pass's draws go: the frame's instance buffer, whether to merge, what to count.
struct DrawSubmission {
    InstanceWriter& instances;
    bool instancing = true;
    PassDraws& counts;
    uint64_t& drawCalls; // all passes, since the context was made
};

// Batches items (in their submission order) with their keys. With `regroup` every mergeable
// item joins the batch of the first earlier item of an equal key, batches ordered by their first
// item (for passes whose result does not depend on the order between different keys, or where
// that is accepted); without it only runs of consecutive equal keys merge, so the order is kept.
// Within a batch the items keep their order (instances rasterize in order). Writes each batch's
// matrices contiguously; items that no longer fit the buffer are dropped.
std::vector<DrawBatch> batchDraws(std::span<const DrawItem* const> items, std::span<const BatchKey> keys, bool regroup,
                                  InstanceWriter& instances);

} // namespace penumbra
