// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <string>
#include <vector>

namespace penumbra {

class Window;

// The glue between the GLFW window and Vulkan: the only render file that includes GLFW.
// penumbra-headless links SurfaceHeadless.cpp instead (no extensions, no surface).
std::vector<std::string> surfaceInstanceExtensions();
VkSurfaceKHR createWindowSurface(VkInstance instance, Window& window);

} // namespace penumbra
