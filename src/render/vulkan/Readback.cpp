// SPDX-License-Identifier: MIT
#include "render/vulkan/Readback.h"

#include <glm/gtc/packing.hpp>

#include <cstring>

namespace penumbra {
namespace {

void copyImage(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer) {
    VkBufferImageCopy region{.bufferOffset = 0,
                             .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .imageExtent = {extent.width, extent.height, 1}};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
}

} // namespace

Readback::~Readback() {
    mResources.destroyNow(mDisplay);
    mResources.destroyNow(mHdr);
}

void Readback::recordDisplay(VkCommandBuffer cmd, const FrameTarget& target) {
    mDisplayExtent = target.extent;
    mSwapRedBlue = target.format == VK_FORMAT_B8G8R8A8_SRGB || target.format == VK_FORMAT_B8G8R8A8_UNORM;
    mDisplay = mResources.createBuffer(VkDeviceSize(target.extent.width) * target.extent.height * 4,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback, "penumbra.readback.display");
    transitionImage(cmd, target.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    copyImage(cmd, target.image, target.extent, mDisplay.buffer);
    transitionImage(cmd, target.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void Readback::recordHdr(VkCommandBuffer cmd, const GpuImage& hdr) {
    mHdrExtent = hdr.desc.extent;
    mHdr = mResources.createBuffer(VkDeviceSize(mHdrExtent.width) * mHdrExtent.height * 8,
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback, "penumbra.readback.hdr");
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
    copyImage(cmd, hdr.image, mHdrExtent, mHdr.buffer);
    transitionImage(cmd, hdr, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

Image8 Readback::display() const {
    Image8 out;
    if (!mDisplay.buffer) return out;
    out.width = mDisplayExtent.width;
    out.height = mDisplayExtent.height;
    out.rgba.resize(size_t(out.width) * out.height * 4);
    std::memcpy(out.rgba.data(), mDisplay.mapped(), out.rgba.size());
    if (mSwapRedBlue)
        for (size_t i = 0; i < out.rgba.size(); i += 4) std::swap(out.rgba[i], out.rgba[i + 2]);
    for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
    return out;
}

ImageF Readback::hdr() const {
    ImageF out;
    if (!mHdr.buffer) return out;
    out.width = mHdrExtent.width;
    out.height = mHdrExtent.height;
    const size_t n = size_t(out.width) * out.height * 4;
    out.rgba.resize(n);
    const auto* half = static_cast<const uint16_t*>(mHdr.mapped());
    for (size_t i = 0; i < n; ++i) out.rgba[i] = glm::unpackHalf1x16(half[i]);
    return out;
}

} // namespace penumbra
