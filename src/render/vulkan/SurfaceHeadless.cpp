// SPDX-License-Identifier: MIT
// Surface glue for penumbra-headless: no window system, so no surface extensions and no surface.
#include "render/vulkan/Surface.h"

namespace penumbra {

std::vector<std::string> surfaceInstanceExtensions() { return {}; }

VkSurfaceKHR createWindowSurface(VkInstance, Window&) { return VK_NULL_HANDLE; }

} // namespace penumbra
