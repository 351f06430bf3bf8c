// SPDX-License-Identifier: MIT
#include "render/shader/SpirvValidator.h"

#include <spirv-tools/libspirv.hpp>

#include <cstdio>

namespace penumbra {
namespace {

constexpr uint32_t kMagic = 0x07230203u;
constexpr uint32_t kMagicSwapped = 0x03022307u;
constexpr size_t kHeaderWords = 5;
constexpr size_t kMaxWords = size_t(64) << 20; // 256 MiB; real shaders are a few hundred KiB

std::string hex(uint32_t v) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", v);
    return text;
}

Error invalid(const std::string& name, const std::string& why) { return Error{name + ": invalid SPIR-V: " + why}; }

} // namespace

Status validateSpirv(const std::vector<uint32_t>& words, const std::string& name) {
    if (words.size() < kHeaderWords)
        return invalid(name, std::to_string(words.size()) + " words, shorter than the 5-word header");
    if (words.size() > kMaxWords) return invalid(name, std::to_string(words.size()) + " words, more than 64 Mi");
    if (words[0] == kMagicSwapped) return invalid(name, "the words are byte-swapped (magic " + hex(words[0]) + ")");
    if (words[0] != kMagic) return invalid(name, "bad magic number " + hex(words[0]) + " (expected 0x07230203)");
    const uint32_t version = words[1];
    const uint32_t major = (version >> 16) & 0xFFu, minor = (version >> 8) & 0xFFu;
    if ((version & 0xFF0000FFu) != 0 || major != 1 || minor > 6)
        return invalid(name, "unsupported version word " + hex(version) + " (expected SPIR-V 1.0 to 1.6)");
    if (words[3] == 0) return invalid(name, "id bound is 0");
    if (words[4] != 0) return invalid(name, "reserved schema word is " + hex(words[4]) + ", not 0");

    std::string message;
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
    tools.SetMessageConsumer([&message](spv_message_level_t level, const char*, const spv_position_t& position,
                                        const char* text) {
        if (level > SPV_MSG_ERROR || !message.empty()) return; // keep the first error
        message = text ? text : "unknown error";
        if (position.index > 0) message += " (at word " + std::to_string(position.index) + ")";
    });
    if (!tools.Validate(words.data(), words.size()))
        return invalid(name, message.empty() ? "rejected by the validator (Vulkan 1.3)" : message);
    return Status::success();
}

} // namespace penumbra
