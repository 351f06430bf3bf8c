// SPDX-License-Identifier: MIT
#include "render/passes/HdrOverridePass.h"

#include <glm/gtc/packing.hpp>

#include <cstring>

namespace penumbra {

HdrOverridePass::HdrOverridePass(GpuResources& resources) : mResources(resources) {}

HdrOverridePass::~HdrOverridePass() { mResources.destroyNow(mStaging); }

void HdrOverridePass::set(const ImageF& image) {
    const size_t pixels = size_t(image.width) * image.height;
    if (pixels == 0 || image.rgba.size() != pixels * 4) {
        mResources.destroyNow(mStaging);
        mWidth = mHeight = 0;
        return;
    }
    const VkDeviceSize bytes = VkDeviceSize(pixels) * 4 * sizeof(uint16_t);
    if (!mStaging.buffer || mWidth != image.width || mHeight != image.height) {
        mResources.destroyNow(mStaging);
        mStaging = mResources.createBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload,
                                           "penumbra.hdrOverride.staging");
        mWidth = image.width;
        mHeight = image.height;
    }
    auto* half = static_cast<uint16_t*>(mStaging.mapped());
    for (size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c) half[i * 4 + c] = glm::packHalf1x16(image.rgba[i * 4 + c]);
        half[i * 4 + 3] = glm::packHalf1x16(1.0f);
    }
}

bool HdrOverridePass::record(VkCommandBuffer cmd, const GpuImage& hdr) const {
    if (!active() || hdr.desc.extent.width != mWidth || hdr.desc.extent.height != mHeight) return false;
    // The scene passes wrote the target as a colour attachment or (compute deferred) storage image.
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                   .imageExtent = {mWidth, mHeight, 1}};
    vkCmdCopyBufferToImage(cmd, mStaging.buffer, hdr.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    return true;
}

} // namespace penumbra
