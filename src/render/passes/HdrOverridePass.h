// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Image.h"
#include "render/vulkan/GpuResources.h"

namespace penumbra {

// Replaces the scene's HDR target with a given linear image after the scene passes, so that the
// post pass (exposure, tone mapping, grading) shows it exactly as it shows the engine's own image:
// the editor's Reference window flips between the two this way. A copy, not a pass of its own.
class HdrOverridePass {
public:
    explicit HdrOverridePass(GpuResources& resources);
    ~HdrOverridePass();
    HdrOverridePass(const HdrOverridePass&) = delete;
    HdrOverridePass& operator=(const HdrOverridePass&) = delete;

    // Stages `image` (RGB used, alpha written as 1) as the target's half floats; no frame may be
    // in flight. An empty image switches the override off.
    void set(const ImageF& image);
    bool active() const { return mStaging.buffer != VK_NULL_HANDLE; }
    // Records the copy when the staged image has the target's size; returns whether it did.
    // `hdr` is in SHADER_READ_ONLY_OPTIMAL after the scene passes and is left so.
    bool record(VkCommandBuffer cmd, const GpuImage& hdr) const;

private:
    GpuResources& mResources;
    GpuBuffer mStaging;
    uint32_t mWidth = 0, mHeight = 0;
};

} // namespace penumbra
