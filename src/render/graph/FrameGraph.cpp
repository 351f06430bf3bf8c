// SPDX-License-Identifier: MIT
#include "render/graph/FrameGraph.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

struct AccessInfo {
    VkImageLayout layout;
    VkPipelineStageFlags2 stage;
    VkAccessFlags2 access;
    VkImageUsageFlags usage;
    bool reads, writes, discards;
};

constexpr VkAccessFlags2 kWriteAccess = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT;

AccessInfo info(GraphAccess a) {
    constexpr auto kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    constexpr auto kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    constexpr auto kGeneral = VK_IMAGE_LAYOUT_GENERAL;
    constexpr auto kStorage = VK_IMAGE_USAGE_STORAGE_BIT;
    switch (a) {
    case GraphAccess::SampledCompute:
        return {kRead, kCompute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_USAGE_SAMPLED_BIT, true, false, false};
    case GraphAccess::SampledFragment:
        return {kRead, kFragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_USAGE_SAMPLED_BIT, true, false, false};
    case GraphAccess::StorageReadCompute:
        return {kGeneral, kCompute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, kStorage, true, false, false};
    case GraphAccess::StorageReadFragment:
        return {kGeneral, kFragment, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, kStorage, true, false, false};
    case GraphAccess::StorageReadWriteCompute:
        return {kGeneral, kCompute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kStorage,
                true, true, false};
    case GraphAccess::StorageWriteCompute:
        return {kGeneral, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kStorage, false, true, true};
    case GraphAccess::ColorWrite:
        return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, false, true, true};
    case GraphAccess::ColorLoadWrite:
        return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, true, true, false};
    }
    return {};
}

bool fail(std::string* why, std::string text) {
    if (why) *why = std::move(text);
    return false;
}

VkPipelineStageFlags2 orNone(VkPipelineStageFlags2 s) { return s ? s : VK_PIPELINE_STAGE_2_NONE; }

} // namespace

FrameGraph::~FrameGraph() = default;

void FrameGraph::reset(VkExtent2D target) {
    mTarget = target;
    mResources.clear();
    mPasses.clear();
    mOrder.clear();
}

FrameGraph::Id FrameGraph::importImage(std::string name, const GraphImage& image, VkImageAspectFlags aspect,
                                       const GraphState& start, const GraphState& end, bool output) {
    Resource r;
    r.name = std::move(name);
    r.imported = true;
    r.output = output;
    r.image = image;
    r.aspect = aspect;
    r.start = start;
    r.end = end;
    mResources.push_back(std::move(r));
    return Id(mResources.size() - 1);
}

FrameGraph::Id FrameGraph::importBuffer(std::string name, VkBuffer buffer, const GraphState& start,
                                        const GraphState& end, bool output) {
    Resource r;
    r.name = std::move(name);
    r.isImage = false;
    r.imported = true;
    r.output = output;
    r.buffer = buffer;
    r.start = start;
    r.end = end;
    mResources.push_back(std::move(r));
    return Id(mResources.size() - 1);
}

FrameGraph::Id FrameGraph::createImage(std::string name, const GraphImageDesc& desc) {
    Resource r;
    r.name = std::move(name);
    r.desc = desc;
    const float s = std::max(desc.scale, 1e-6f);
    r.image.extent = {std::max(1u, uint32_t(std::ceil(float(mTarget.width) * s))),
                      std::max(1u, uint32_t(std::ceil(float(mTarget.height) * s)))};
    r.image.format = desc.format;
    mResources.push_back(std::move(r));
    return Id(mResources.size() - 1);
}

void FrameGraph::addPass(std::string name, std::vector<Use> uses, Run run) {
    mPasses.push_back({std::move(name), std::move(uses), std::move(run), false});
}

bool FrameGraph::compile(std::string* why) {
    const size_t n = mPasses.size();
    for (const Pass& p : mPasses)
        for (const Use& u : p.uses) {
            if (u.resource >= mResources.size()) return fail(why, "frame graph: pass " + p.name + " uses an unknown resource");
            const GraphAccess a = u.access;
            if (!mResources[u.resource].isImage && (a == GraphAccess::SampledCompute || a == GraphAccess::SampledFragment ||
                                                    a == GraphAccess::ColorWrite || a == GraphAccess::ColorLoadWrite))
                return fail(why, "frame graph: pass " + p.name + " uses buffer " + mResources[u.resource].name +
                                     " as an image");
        }
    // Writers of one resource keep their declaration order. A pass that reads a resource it does
    // not write depends on the writers declared before it, or, when none is, on all of them (an
    // effect may declare its consumer first). A resource overwritten after being read is a new
    // resource (the graph does not order a read before a later write).
    std::vector<std::vector<uint32_t>> deps(n);
    auto writes = [&](uint32_t p, Id r) {
        return std::any_of(mPasses[p].uses.begin(), mPasses[p].uses.end(),
                           [&](const Use& u) { return u.resource == r && info(u.access).writes; });
    };
    for (uint32_t p = 0; p < n; ++p)
        for (const Use& u : mPasses[p].uses) {
            const bool selfWrites = writes(p, u.resource);
            bool earlier = false;
            for (uint32_t q = 0; q < p; ++q) earlier = earlier || writes(q, u.resource);
            for (uint32_t q = 0; q < n; ++q)
                if (q != p && writes(q, u.resource) && (q < p || (!selfWrites && !earlier)) &&
                    std::find(deps[p].begin(), deps[p].end(), q) == deps[p].end())
                    deps[p].push_back(q);
        }
    // Alive: writes an output, or is a dependency of an alive pass.
    for (Pass& p : mPasses) p.alive = false;
    std::vector<uint32_t> work;
    for (uint32_t p = 0; p < n; ++p)
        for (const Use& u : mPasses[p].uses)
            if (info(u.access).writes && mResources[u.resource].output && !mPasses[p].alive) {
                mPasses[p].alive = true;
                work.push_back(p);
            }
    while (!work.empty()) {
        const uint32_t p = work.back();
        work.pop_back();
        for (uint32_t q : deps[p])
            if (!mPasses[q].alive) {
                mPasses[q].alive = true;
                work.push_back(q);
            }
    }
    // Kahn's order over the alive passes, the earliest declared first among the ready ones.
    mOrder.clear();
    std::vector<int> pending(n, 0);
    for (uint32_t p = 0; p < n; ++p)
        if (mPasses[p].alive) pending[p] = int(deps[p].size());
    std::vector<bool> done(n, false);
    for (size_t step = 0;; ++step) {
        int next = -1;
        for (uint32_t p = 0; p < n && next < 0; ++p)
            if (mPasses[p].alive && !done[p] && pending[p] == 0) next = int(p);
        if (next < 0) break;
        done[size_t(next)] = true;
        mOrder.push_back(uint32_t(next));
        for (uint32_t p = 0; p < n; ++p)
            for (uint32_t q : deps[p])
                if (q == uint32_t(next)) pending[p]--;
    }
    const size_t alive = size_t(std::count_if(mPasses.begin(), mPasses.end(), [](const Pass& p) { return p.alive; }));
    if (mOrder.size() != alive) return fail(why, "frame graph: the passes' reads form a cycle");
    // Lifetimes and usages.
    for (Resource& r : mResources) {
        r.firstUse = r.lastUse = -1;
        r.usage = 0;
        r.slot = -1;
    }
    for (size_t i = 0; i < mOrder.size(); ++i)
        for (const Use& u : mPasses[mOrder[i]].uses) {
            Resource& r = mResources[u.resource];
            if (r.firstUse < 0) r.firstUse = int(i);
            r.lastUse = int(i);
            r.usage |= info(u.access).usage;
        }
    // Transient images share an allocation of their format and size when one's last use comes
    // before the other's first.
    mSlots.clear();
    std::vector<Id> transients;
    for (Id id = 0; id < mResources.size(); ++id)
        if (!mResources[id].imported && mResources[id].firstUse >= 0) transients.push_back(id);
    std::sort(transients.begin(), transients.end(),
              [&](Id a, Id b) { return mResources[a].firstUse < mResources[b].firstUse; });
    for (Id id : transients) {
        Resource& r = mResources[id];
        for (size_t s = 0; s < mSlots.size() && r.slot < 0; ++s) {
            Slot& slot = mSlots[s];
            if (slot.format == r.image.format && slot.extent.width == r.image.extent.width &&
                slot.extent.height == r.image.extent.height && slot.lastUse < r.firstUse)
                r.slot = int(s);
        }
        if (r.slot < 0) {
            mSlots.push_back({r.image.format, r.image.extent, 0, -1});
            r.slot = int(mSlots.size() - 1);
        }
        mSlots[size_t(r.slot)].usage |= r.usage;
        mSlots[size_t(r.slot)].lastUse = r.lastUse;
    }
    return true;
}

void FrameGraph::realize(GpuResources& resources, Graveyard& graveyard) {
    bool same = mAllocations.size() == mSlots.size();
    for (size_t s = 0; same && s < mSlots.size(); ++s) {
        const Slot& a = mAllocations[s].slot;
        const Slot& b = mSlots[s];
        same = a.format == b.format && a.extent.width == b.extent.width && a.extent.height == b.extent.height &&
               (a.usage & b.usage) == b.usage;
    }
    if (!same) {
        for (Allocation& a : mAllocations) graveyard.images.push_back(a.image);
        mAllocations.clear();
        for (size_t s = 0; s < mSlots.size(); ++s) {
            Allocation a;
            a.slot = mSlots[s];
            a.image = resources.createImage({.extent = a.slot.extent, .format = a.slot.format, .usage = a.slot.usage},
                                            "penumbra.graph.transient" + std::to_string(s));
            mAllocations.push_back(std::move(a));
        }
    }
    for (Resource& r : mResources)
        if (r.slot >= 0) {
            r.image.image = mAllocations[size_t(r.slot)].image.image;
            r.image.view = mAllocations[size_t(r.slot)].image.view;
        }
}

void FrameGraph::destroy(GpuResources& resources) {
    for (Allocation& a : mAllocations) resources.destroyNow(a.image);
    mAllocations.clear();
}

void FrameGraph::recordBarriers(VkCommandBuffer cmd, const Pass& pass) {
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<VkBufferMemoryBarrier2> buffers;
    auto emit = [&](Resource& r, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkImageLayout from,
                    VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout to) {
        if (r.isImage)
            images.push_back({.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                              .srcStageMask = orNone(srcStage),
                              .srcAccessMask = srcAccess,
                              .dstStageMask = dstStage,
                              .dstAccessMask = dstAccess,
                              .oldLayout = from,
                              .newLayout = to,
                              .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                              .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                              .image = r.image.image,
                              .subresourceRange = {r.aspect, 0, 1, 0, 1}});
        else
            buffers.push_back({.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                               .srcStageMask = orNone(srcStage),
                               .srcAccessMask = srcAccess,
                               .dstStageMask = dstStage,
                               .dstAccessMask = dstAccess,
                               .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                               .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                               .buffer = r.buffer,
                               .offset = 0,
                               .size = VK_WHOLE_SIZE});
    };
    for (const Use& u : pass.uses) {
        Resource& r = mResources[u.resource];
        GraphState& s = r.now;
        const AccessInfo a = info(u.access);
        const VkImageLayout layout = r.isImage ? a.layout : VK_IMAGE_LAYOUT_UNDEFINED;
        if (a.writes) {
            // Write after read or write: every earlier use finishes first.
            const VkImageLayout from = a.discards ? VK_IMAGE_LAYOUT_UNDEFINED : s.layout;
            emit(r, s.writeStages | s.readStages | s.visibleStages, s.writeAccess, from, a.stage, a.access, layout);
            s = {layout, a.stage, a.access & kWriteAccess, 0, 0, 0};
        } else if (r.isImage && s.layout != layout) {
            emit(r, s.writeStages | s.readStages | s.visibleStages, s.writeAccess, s.layout, a.stage, a.access, layout);
            s = {layout, 0, 0, a.stage, a.stage, a.access};
        } else if ((s.visibleStages & a.stage) != a.stage || (s.visibleAccess & a.access) != a.access) {
            // Read after write: the write (or the barrier that made it visible elsewhere) first.
            emit(r, s.writeStages | s.visibleStages, s.writeAccess, s.layout, a.stage, a.access, layout);
            s.visibleStages |= a.stage;
            s.visibleAccess |= a.access;
            s.readStages |= a.stage;
        } else {
            s.readStages |= a.stage;
        }
        if (r.slot >= 0) mAllocations[size_t(r.slot)].stages |= a.stage;
    }
    if (images.empty() && buffers.empty()) return;
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                         .bufferMemoryBarrierCount = uint32_t(buffers.size()),
                         .pBufferMemoryBarriers = buffers.data(),
                         .imageMemoryBarrierCount = uint32_t(images.size()),
                         .pImageMemoryBarriers = images.data()};
    vkCmdPipelineBarrier2(cmd, &dep);
}

void FrameGraph::execute(VkCommandBuffer cmd) {
    // Transients start undefined, after whatever used their allocation in the last frame.
    std::vector<VkPipelineStageFlags2> before(mAllocations.size());
    for (size_t s = 0; s < mAllocations.size(); ++s) {
        before[s] = mAllocations[s].stages;
        mAllocations[s].stages = 0;
    }
    for (Resource& r : mResources) {
        if (r.imported) r.now = r.start;
        else if (r.slot >= 0) r.now = {VK_IMAGE_LAYOUT_UNDEFINED, 0, 0, before[size_t(r.slot)], 0, 0};
    }
    for (uint32_t p : mOrder) {
        recordBarriers(cmd, mPasses[p]);
        mPasses[p].run(cmd, *this);
    }
    // Imported resources end where the commands after the graph expect them.
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (Resource& r : mResources) {
        if (!r.imported || r.firstUse < 0) continue;
        const GraphState& s = r.now;
        const VkPipelineStageFlags2 used = s.writeStages | s.readStages | s.visibleStages;
        const bool layoutOk = !r.isImage || s.layout == r.end.layout;
        if (layoutOk && (used & ~r.end.visibleStages) == 0) continue;
        if (r.isImage)
            images.push_back({.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                              .srcStageMask = orNone(used),
                              .srcAccessMask = s.writeAccess,
                              .dstStageMask = r.end.visibleStages,
                              .dstAccessMask = r.end.visibleAccess,
                              .oldLayout = s.layout,
                              .newLayout = r.end.layout,
                              .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                              .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                              .image = r.image.image,
                              .subresourceRange = {r.aspect, 0, 1, 0, 1}});
        else
            buffers.push_back({.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                               .srcStageMask = orNone(used),
                               .srcAccessMask = s.writeAccess,
                               .dstStageMask = r.end.visibleStages,
                               .dstAccessMask = r.end.visibleAccess,
                               .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                               .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                               .buffer = r.buffer,
                               .offset = 0,
                               .size = VK_WHOLE_SIZE});
    }
    if (images.empty() && buffers.empty()) return;
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                         .bufferMemoryBarrierCount = uint32_t(buffers.size()),
                         .pBufferMemoryBarriers = buffers.data(),
                         .imageMemoryBarrierCount = uint32_t(images.size()),
                         .pImageMemoryBarriers = images.data()};
    vkCmdPipelineBarrier2(cmd, &dep);
}

std::vector<std::string> FrameGraph::schedule() const {
    std::vector<std::string> names;
    for (uint32_t p : mOrder) names.push_back(mPasses[p].name);
    return names;
}

} // namespace penumbra
