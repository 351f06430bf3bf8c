// SPDX-License-Identifier: MIT
#include "render/DrawBatches.h"

#include <unordered_map>

namespace penumbra {
namespace {

struct KeyHash {
    size_t operator()(const BatchKey& k) const {
        uint64_t h = (uint64_t(k.mesh) << 32 | k.material) * 0x9E3779B97F4A7C15ull;
        return size_t(h ^ (uint64_t(k.variant) * 0xC2B2AE3D27D4EB4Full) ^ (h >> 29));
    }
};

} // namespace

std::vector<DrawBatch> batchDraws(std::span<const DrawItem* const> items, std::span<const BatchKey> keys, bool regroup,
                                  InstanceWriter& instances) {
    const size_t n = std::min(items.size(), keys.size());
    std::vector<uint32_t> groupOf(n);
    std::vector<uint32_t> groupSize;
    std::unordered_map<BatchKey, uint32_t, KeyHash> byKey;
    for (size_t i = 0; i < n; ++i) {
        const BatchKey& k = keys[i];
        uint32_t g = uint32_t(groupSize.size());
        if (k.mergeable && i > 0 && keys[i - 1].mergeable && keys[i - 1] == k) g = groupOf[i - 1];
        else if (k.mergeable && regroup) g = byKey.try_emplace(k, g).first->second;
        if (g == groupSize.size()) groupSize.push_back(0);
        groupOf[i] = g;
        groupSize[g]++;
    }
    // Items in batch order: a counting sort by group, stable within each.
    std::vector<uint32_t> start(groupSize.size() + 1, 0);
    for (size_t g = 0; g < groupSize.size(); ++g) start[g + 1] = start[g] + groupSize[g];
    std::vector<uint32_t> order(n);
    std::vector<uint32_t> next(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i) order[next[groupOf[i]]++] = uint32_t(i);

    std::vector<DrawBatch> batches;
    batches.reserve(groupSize.size());
    for (size_t g = 0; g < groupSize.size(); ++g) {
        DrawBatch b;
        for (uint32_t j = start[g]; j < start[g + 1]; ++j) {
            uint32_t index = 0;
            if (!instances.write(items[order[j]]->world, index)) break;
            if (b.count == 0) {
                b.item = items[order[j]];
                b.firstInstance = index;
            }
            b.count++;
        }
        if (b.count == 0) break; // the buffer is full
        batches.push_back(b);
    }
    return batches;
}

} // namespace penumbra
