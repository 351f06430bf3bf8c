// SPDX-License-Identifier: MIT
#pragma once
#include <vulkan/vulkan.h>

namespace penumbra {

const char* vkResultName(VkResult result);
[[noreturn]] void vkCheckFailed(VkResult result, const char* expr, const char* file, int line);

} // namespace penumbra

// Always on, release included: a failed call that is not an expected result is a programmer or
// driver error; it is logged with its result name and location, then the process aborts.
#define VK_CHECK(expr)                                                                   \
    do {                                                                                 \
        VkResult vkCheckResult_ = (expr);                                                \
        if (vkCheckResult_ != VK_SUCCESS)                                                \
            ::penumbra::vkCheckFailed(vkCheckResult_, #expr, __FILE__, __LINE__);        \
    } while (0)
