// SPDX-License-Identifier: MIT
#include "render/vulkan/VkCheck.h"

#include <cstdio>
#include <cstdlib>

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

void vkCheckFailed(VkResult result, const char* expr, const char* file, int line) {
    std::fprintf(stderr, "[fatal] vulkan: %s returned %s (%d) at %s:%d\n", expr, vkResultName(result),
                 static_cast<int>(result), file, line);
    std::fflush(stderr);
    std::abort();
}

} // namespace penumbra
