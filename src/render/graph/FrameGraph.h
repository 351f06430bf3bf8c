// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/GpuResources.h"

#include <functional>
#include <string>
#include <vector>

namespace penumbra {

// How a pass touches a resource. Images: Sampled* in SHADER_READ_ONLY_OPTIMAL, Storage* in
// GENERAL, ColorWrite as a colour attachment (COLOR_ATTACHMENT_OPTIMAL). Buffers: Storage* only.
enum class GraphAccess : uint8_t {
    SampledCompute,
    SampledFragment,
    StorageReadCompute,
    StorageReadFragment,
    StorageReadWriteCompute, // reads what earlier passes wrote, then writes
    StorageWriteCompute,     // overwrites every byte or texel it keeps (earlier contents are not read)
    ColorWrite,              // loadOp DONT_CARE or CLEAR: earlier contents are discarded
    ColorLoadWrite,          // loadOp LOAD
};

// A transient image: its format and size relative to the graph's target (scale 0.5: half width
// and height, rounded up, at least 1).
struct GraphImageDesc {
    VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
    float scale = 1.0f;
};

// Where an imported resource stands when the graph starts or must stand when it ends.
// Start: `layout` (images), the stages and accesses of its last write that no barrier has yet
// made visible (`writeStages`/`writeAccess`), the stages that read it since (`readStages`), and
// the stages a barrier has made its contents visible to (`visibleStages`). End: the graph leaves
// it in `layout`, with every use ordered before `visibleStages` and its writes visible there
// (writeStages/readStages unused), for the commands recorded after the graph.
struct GraphState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 writeStages = 0;
    VkAccessFlags2 writeAccess = 0;
    VkPipelineStageFlags2 readStages = 0;
    VkPipelineStageFlags2 visibleStages = 0;
    VkAccessFlags2 visibleAccess = 0;
};

struct GraphImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_UNDEFINED;
};

// The post chain's frame graph. Each frame: reset(), import and create resources, add passes with
// the accesses they make, compile() (orders the passes so that each comes after the writers of
// what it reads, drops those whose writes nobody alive reads, finds the transient images'
// lifetimes and lets images of one format and size whose lifetimes do not overlap share one
// allocation), realize() (allocates what changed), execute() (the barriers and layout transitions
// before every pass, then the pass). A pass is alive if it writes an imported resource marked as
// an output, or writes what an alive pass reads. compile() needs no device.
class FrameGraph {
public:
    using Id = uint32_t;
    using Run = std::function<void(VkCommandBuffer, const FrameGraph&)>;
    struct Use {
        Id resource;
        GraphAccess access;
    };

    FrameGraph() = default;
    ~FrameGraph();
    FrameGraph(const FrameGraph&) = delete;
    FrameGraph& operator=(const FrameGraph&) = delete;

    void reset(VkExtent2D target);
    Id importImage(std::string name, const GraphImage& image, VkImageAspectFlags aspect, const GraphState& start,
                   const GraphState& end, bool output);
    Id importBuffer(std::string name, VkBuffer buffer, const GraphState& start, const GraphState& end, bool output);
    Id createImage(std::string name, const GraphImageDesc& desc);
    void addPass(std::string name, std::vector<Use> uses, Run run);

    // False (and the reason in *why) when a pass uses an unknown resource or a buffer as an image
    // attachment, or the reads form a cycle.
    bool compile(std::string* why = nullptr);
    // Allocates the transient images (again when their formats, sizes or usages changed; the old
    // ones go to `graveyard`, freed once the frames that used them are done).
    void realize(GpuResources& resources, Graveyard& graveyard);
    void execute(VkCommandBuffer cmd);
    // Frees every allocation now (no frame may be in flight).
    void destroy(GpuResources& resources);

    // After compile(): the alive passes' names in execution order; the number of allocations the
    // transient images need.
    std::vector<std::string> schedule() const;
    size_t allocationCount() const { return mSlots.size(); }
    // During a pass's run.
    const GraphImage& image(Id id) const { return mResources[id].image; }
    VkBuffer buffer(Id id) const { return mResources[id].buffer; }
    VkExtent2D targetExtent() const { return mTarget; }

private:
    struct Resource {
        std::string name;
        bool isImage = true;
        bool imported = false;
        bool output = false;
        GraphImageDesc desc;
        GraphImage image;
        VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
        VkBuffer buffer = VK_NULL_HANDLE;
        GraphState start, end, now;
        VkImageUsageFlags usage = 0;
        int firstUse = -1, lastUse = -1; // positions in mOrder
        int slot = -1;                   // transient: index into mSlots
    };
    struct Pass {
        std::string name;
        std::vector<Use> uses;
        Run run;
        bool alive = false;
    };
    // One allocation shared by transient images of one format and size.
    struct Slot {
        VkFormat format = VK_FORMAT_UNDEFINED;
        VkExtent2D extent{};
        VkImageUsageFlags usage = 0;
        int lastUse = -1;
    };
    struct Allocation {
        Slot slot;
        GpuImage image;
        VkPipelineStageFlags2 stages = 0; // every stage that used it in the last frame
    };

    void recordBarriers(VkCommandBuffer cmd, const Pass& pass);

    VkExtent2D mTarget{};
    std::vector<Resource> mResources;
    std::vector<Pass> mPasses;
    std::vector<uint32_t> mOrder; // alive passes in execution order
    std::vector<Slot> mSlots;
    std::vector<Allocation> mAllocations; // persists across frames, one per slot once realized
};

} // namespace penumbra
