// SPDX-License-Identifier: MIT
#include "render/vulkan/VkCheck.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace penumbra {

const char* vkResultName(VkResult result) {
    switch (result) {
#define PENUMBRA_RESULT(r) case r: return #r;
        PENUMBRA_RESULT(VK_SUCCESS)
        PENUMBRA_RESULT(VK_NOT_READY)
        PENUMBRA_RESULT(VK_TIMEOUT)
        PENUMBRA_RESULT(VK_EVENT_SET)
        PENUMBRA_RESULT(VK_EVENT_RESET)
        PENUMBRA_RESULT(VK_INCOMPLETE)
        PENUMBRA_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        PENUMBRA_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        PENUMBRA_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        PENUMBRA_RESULT(VK_ERROR_DEVICE_LOST)
        PENUMBRA_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        PENUMBRA_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        PENUMBRA_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        PENUMBRA_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        PENUMBRA_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        PENUMBRA_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        PENUMBRA_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        PENUMBRA_RESULT(VK_ERROR_FRAGMENTED_POOL)
        PENUMBRA_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        PENUMBRA_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        PENUMBRA_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        PENUMBRA_RESULT(VK_SUBOPTIMAL_KHR)
        PENUMBRA_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef PENUMBRA_RESULT
    default: return "VK_RESULT_UNKNOWN";
    }
}

namespace {

struct FatalState {
    VulkanFatalHandler handler = nullptr;
    void* context = nullptr;
};
FatalState gFatal;

struct InjectionState {
    bool parsed = false;
    VkResult result = VK_SUCCESS;
    uint64_t at = 0;
    uint64_t calls = 0;
};
InjectionState gInjection;

void parseInjection() {
    gInjection.parsed = true;
    const char* spec = std::getenv("PENUMBRA_INJECT_VK_FAULT");
    if (!spec || !*spec) return;
    const std::string s(spec);
    const size_t at = s.find('@');
    if (at == std::string::npos) return;
    const std::string kind = s.substr(0, at);
    gInjection.result = kind == "device-lost" ? VK_ERROR_DEVICE_LOST
                        : kind == "oom"       ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                                              : VK_SUCCESS;
    gInjection.at = std::strtoull(s.c_str() + at + 1, nullptr, 10);
}

} // namespace

void setVulkanFatalHandler(VulkanFatalHandler handler, void* context) { gFatal = {handler, context}; }

VkResult injectVulkanFault(VkResult actual) {
    if (!gInjection.parsed) parseInjection();
    if (gInjection.result == VK_SUCCESS) return actual;
    return ++gInjection.calls == gInjection.at ? gInjection.result : actual;
}

void vkCheckFailed(VkResult result, const char* expr, const char* file, int line) {
    std::fprintf(stderr, "[fatal] vulkan: %s returned %s (%d) at %s:%d\n", expr, vkResultName(result),
                 static_cast<int>(result), file, line);
    std::fflush(stderr);
    const bool recoverable = result == VK_ERROR_DEVICE_LOST || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
                             result == VK_ERROR_OUT_OF_HOST_MEMORY;
    if (recoverable && gFatal.handler) gFatal.handler(gFatal.context, result);
    std::abort();
}

} // namespace penumbra
