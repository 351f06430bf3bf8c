// SPDX-License-Identifier: MIT
#pragma once
#include "render/vulkan/VkCheck.h"

#include <string>
#include <vector>

namespace penumbra {

class Window;

// The glue between the GLFW window and Vulkan: the only render file that includes GLFW.
std::vector<std::string> surfaceInstanceExtensions();
VkSurfaceKHR createWindowSurface(VkInstance instance, Window& window);

} // namespace penumbra
