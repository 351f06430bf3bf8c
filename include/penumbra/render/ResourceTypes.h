// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>

namespace penumbra {

enum class BufferUsage : uint8_t { Vertex, Index, Uniform, Storage, Staging };

struct BufferDesc {
    BufferUsage usage = BufferUsage::Storage;
    uint64_t size = 0;
    bool hostVisible = false; // mapped and written directly by updateBuffer(); else uploads go through staging
    std::string name = "buffer";
};

enum class TextureFormat : uint8_t { Rgba8Srgb, Rgba8Unorm, Rgba16Float, Depth32 };

struct TextureDesc {
    uint32_t width = 1;
    uint32_t height = 1;
    TextureFormat format = TextureFormat::Rgba8Srgb;
    bool cube = false;             // six faces (+X, -X, +Y, -Y, +Z, -Z), packed one after the other
    bool colorAttachment = false;  // can be rendered into
    bool depthAttachment = false;  // Depth32 only
    std::string name = "texture";
};

enum class SamplerFilter : uint8_t { Nearest, Linear };
enum class SamplerAddress : uint8_t { Repeat, ClampToEdge, ClampToBorder };

struct SamplerDescription {
    SamplerFilter filter = SamplerFilter::Linear;
    SamplerAddress address = SamplerAddress::Repeat;
    bool depthCompare = false;
    float anisotropy = 1.0f;
    std::string name = "sampler";
};

} // namespace penumbra
