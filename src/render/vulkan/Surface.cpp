// SPDX-License-Identifier: MIT
#include "render/vulkan/Surface.h"

#include "penumbra/window/Window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace penumbra {

std::vector<std::string> surfaceInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    std::vector<std::string> out;
    for (uint32_t i = 0; i < count; ++i) out.emplace_back(names[i]);
    return out;
}

VkSurfaceKHR createWindowSurface(VkInstance instance, Window& window) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (glfwCreateWindowSurface(instance, static_cast<GLFWwindow*>(window.nativeHandle()), nullptr, &surface) !=
        VK_SUCCESS)
        return VK_NULL_HANDLE;
    return surface;
}

} // namespace penumbra
