// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/RenderSettings.h"
#include "render/graph/FrameGraph.h"

namespace penumbra {

inline constexpr FrameGraph::Id kNoResource = ~0u;

// What the post chain's effects see of a frame. Effects declare their passes into `graph` in
// registration order (PostChain.cpp) and leave what later effects read in the fields below.
struct PostFrame {
    FrameGraph& graph;
    const RenderSettings& settings;
    uint32_t frameIndex = 0; // frame-in-flight slot: per-slot descriptor sets are free to write
    float dt = 0.0f;         // seconds since the last frame
    FrameGraph::Id hdr = kNoResource;    // the scene's HDR image (imported)
    FrameGraph::Id target = kNoResource; // the frame target (imported, the output)
    VkFormat targetFormat = VK_FORMAT_UNDEFINED;
    float exposureScale = 1.0f; // manual and physical exposure (PhysicalCamera.h)
    // Automatic exposure's state buffer (always imported; written only with auto exposure on).
    FrameGraph::Id exposureState = kNoResource;
    VkBuffer exposureBuffer = VK_NULL_HANDLE;
    bool autoExposure = false;
};

// One effect of the post chain: declares its passes (with the images and buffers they read and
// write) for this frame, or none when it is off.
class PostEffect {
public:
    virtual ~PostEffect() = default;
    virtual void declare(PostFrame& frame) = 0;
};

} // namespace penumbra
