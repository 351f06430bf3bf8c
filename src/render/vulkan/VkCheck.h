// SPDX-License-Identifier: MIT
#pragma once
#include <vulkan/vulkan.h>

namespace penumbra {

const char* vkResultName(VkResult result);
[[noreturn]] void vkCheckFailed(VkResult result, const char* expr, const char* file, int line);

// Called by vkCheckFailed for VK_ERROR_DEVICE_LOST and the out-of-memory results before the
// process aborts; it may end the process itself (App: recovery autosave, then a distinct exit
// code). Like the signal flag, process-wide: a failed VK_CHECK deep in a pass has no other way out.
using VulkanFatalHandler = void (*)(void* context, VkResult result);
void setVulkanFatalHandler(VulkanFatalHandler handler, void* context);

// Fault injection for tests: with PENUMBRA_INJECT_VK_FAULT=<device-lost|oom>@N the N-th checked
// call (counting from 1) reports that result instead of its own.
VkResult injectVulkanFault(VkResult actual);

} // namespace penumbra

// Always on, release included: a failed call that is not an expected result is a programmer or
// driver error; it is logged with its result name and location, then the process aborts.
#define VK_CHECK(expr)                                                                   \
    do {                                                                                 \
        VkResult vkCheckResult_ = ::penumbra::injectVulkanFault(expr);                   \
        if (vkCheckResult_ != VK_SUCCESS)                                                \
            ::penumbra::vkCheckFailed(vkCheckResult_, #expr, __FILE__, __LINE__);        \
    } while (0)
