// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "render/vulkan/FrameLoop.h"
#include "render/vulkan/GpuResources.h"

namespace penumbra {

// Copies the frame target and/or the HDR image into host-visible buffers during a frame.
// Read the results only after that frame has completed; the buffers die with this object.
class Readback {
public:
    explicit Readback(GpuResources& resources) : mResources(resources) {}
    ~Readback();
    Readback(const Readback&) = delete;
    Readback& operator=(const Readback&) = delete;

    // Target in COLOR_ATTACHMENT_OPTIMAL before and after.
    void recordDisplay(VkCommandBuffer cmd, const FrameTarget& target);
    // HDR image in SHADER_READ_ONLY_OPTIMAL before and after.
    void recordHdr(VkCommandBuffer cmd, const GpuImage& hdr);
    bool pending() const { return mDisplay.buffer || mHdr.buffer; }

    Image8 display() const; // RGBA, sRGB-encoded, row 0 at the top
    ImageF hdr() const;     // linear RGBA floats

private:
    GpuResources& mResources;
    GpuBuffer mDisplay;
    GpuBuffer mHdr;
    VkExtent2D mDisplayExtent{};
    VkExtent2D mHdrExtent{};
    bool mSwapRedBlue = false;
};

} // namespace penumbra
