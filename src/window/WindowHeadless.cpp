// SPDX-License-Identifier: MIT
// Window for penumbra-headless: no GLFW, no display. create() always fails and
// displayAvailable() is false, so App renders offscreen and no other member is reached;
// they are defined only so the engine links.
#include "penumbra/window/Window.h"

namespace penumbra {

bool Window::displayAvailable() { return false; }

Result<std::unique_ptr<Window>> Window::create(const WindowConfig&, Log&) {
    return Error{"this build has no window support (penumbra-headless); use --headless"};
}

Window::~Window() = default;

void Window::pollEvents() {}
void Window::waitEvents() {}
bool Window::shouldClose() const { return true; }
void Window::requestClose() {}

uint32_t Window::framebufferWidth() const { return 0; }
uint32_t Window::framebufferHeight() const { return 0; }
bool Window::minimized() const { return true; }
bool Window::consumeResized() { return false; }

bool Window::keyDown(Key) const { return false; }
bool Window::keyPressed(Key) const { return false; }
bool Window::mouseDown(MouseButton) const { return false; }
bool Window::uiCapturesMouse() const { return false; }
bool Window::uiCapturesKeyboard() const { return false; }

void Window::setSize(uint32_t, uint32_t) {}
void Window::iconify() {}
void Window::restore() {}
void Window::setTitle(const std::string&) {}

void Window::initImGui() {}
void Window::shutdownImGui() {}
void Window::newImGuiFrame() {}

} // namespace penumbra
