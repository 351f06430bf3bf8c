// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

// Checks SPIR-V before it reaches vkCreateShaderModule: the header (magic number and byte order,
// version 1.0-1.6, id bound, schema word, a sane word count), then SPIRV-Tools' validator for the
// Vulkan 1.3 environment. The error names `name` and says what is wrong (the validator's message
// and word offset where it gives one).
Status validateSpirv(const std::vector<uint32_t>& words, const std::string& name);

} // namespace penumbra
