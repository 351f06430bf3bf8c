// SPDX-License-Identifier: MIT
#include "penumbra/window/Window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <cstdlib>

namespace penumbra {

struct WindowCallbacks {
    static Window& self(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }
    static void framebufferSize(GLFWwindow* w, int, int) { self(w).mResized = true; }
    static void scroll(GLFWwindow* w, double, double dy) { self(w).mScrollAccum += static_cast<float>(dy); }
};

namespace {

GLFWwindow* glfw(void* w) { return static_cast<GLFWwindow*>(w); }

int glfwKey(Key key) {
    switch (key) {
    case Key::W: return GLFW_KEY_W;
    case Key::A: return GLFW_KEY_A;
    case Key::S: return GLFW_KEY_S;
    case Key::D: return GLFW_KEY_D;
    case Key::Q: return GLFW_KEY_Q;
    case Key::E: return GLFW_KEY_E;
    case Key::LeftShift: return GLFW_KEY_LEFT_SHIFT;
    case Key::Space: return GLFW_KEY_SPACE;
    case Key::Escape: return GLFW_KEY_ESCAPE;
    case Key::Tab: return GLFW_KEY_TAB;
    case Key::F1: return GLFW_KEY_F1;
    case Key::F2: return GLFW_KEY_F2;
    case Key::F5: return GLFW_KEY_F5;
    case Key::F12: return GLFW_KEY_F12;
    case Key::Count: break;
    }
    return GLFW_KEY_UNKNOWN;
}

} // namespace

bool Window::displayAvailable() {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

Result<std::unique_ptr<Window>> Window::create(const WindowConfig& config, Log& log) {
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        return Error{std::string("cannot start GLFW: ") + (why ? why : "unknown error")};
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        return Error{"GLFW found no Vulkan loader"};
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(static_cast<int>(config.width), static_cast<int>(config.height),
                                     config.title.c_str(), nullptr, nullptr);
    if (!w) {
        const char* why = nullptr;
        glfwGetError(&why);
        glfwTerminate();
        return Error{std::string("cannot create a window: ") + (why ? why : "unknown error")};
    }
    std::unique_ptr<Window> window(new Window());
    window->mWindow = w;
    glfwSetWindowUserPointer(w, window.get());
    glfwSetFramebufferSizeCallback(w, &WindowCallbacks::framebufferSize);
    glfwSetScrollCallback(w, &WindowCallbacks::scroll);
    log.info("window", "window " + std::to_string(config.width) + "x" + std::to_string(config.height));
    return window;
}

Window::~Window() {
    shutdownImGui();
    if (mWindow) glfwDestroyWindow(glfw(mWindow));
    glfwTerminate();
}

void Window::pollEvents() {
    glfwPollEvents();
    for (int k = 0; k < static_cast<int>(Key::Count); ++k) {
        mKeyPrev[k] = mKeyNow[k];
        mKeyNow[k] = glfwGetKey(glfw(mWindow), glfwKey(static_cast<Key>(k))) == GLFW_PRESS;
    }
    glm::dvec2 m;
    glfwGetCursorPos(glfw(mWindow), &m.x, &m.y);
    mMouseDelta = mHaveMouse ? glm::vec2(m - mLastMouse) : glm::vec2(0.0f);
    mLastMouse = m;
    mHaveMouse = true;
    mScrollDelta = mScrollAccum;
    mScrollAccum = 0.0f;
}

void Window::waitEvents() { glfwWaitEventsTimeout(0.25); }
bool Window::shouldClose() const { return glfwWindowShouldClose(glfw(mWindow)); }
void Window::requestClose() { glfwSetWindowShouldClose(glfw(mWindow), GLFW_TRUE); }

uint32_t Window::framebufferWidth() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(glfw(mWindow), &w, &h);
    return static_cast<uint32_t>(w);
}

uint32_t Window::framebufferHeight() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(glfw(mWindow), &w, &h);
    return static_cast<uint32_t>(h);
}

bool Window::minimized() const {
    return glfwGetWindowAttrib(glfw(mWindow), GLFW_ICONIFIED) || framebufferWidth() == 0 || framebufferHeight() == 0;
}

bool Window::consumeResized() {
    const bool r = mResized;
    mResized = false;
    return r;
}

bool Window::keyDown(Key key) const { return mKeyNow[static_cast<int>(key)]; }
bool Window::keyPressed(Key key) const { return mKeyNow[static_cast<int>(key)] && !mKeyPrev[static_cast<int>(key)]; }

bool Window::mouseDown(MouseButton button) const {
    const int b = button == MouseButton::Left ? GLFW_MOUSE_BUTTON_LEFT
                  : button == MouseButton::Right ? GLFW_MOUSE_BUTTON_RIGHT
                                                 : GLFW_MOUSE_BUTTON_MIDDLE;
    return glfwGetMouseButton(glfw(mWindow), b) == GLFW_PRESS;
}

bool Window::uiCapturesMouse() const { return mImGui && ImGui::GetIO().WantCaptureMouse; }
bool Window::uiCapturesKeyboard() const { return mImGui && ImGui::GetIO().WantCaptureKeyboard; }

void Window::setSize(uint32_t width, uint32_t height) {
    glfwSetWindowSize(glfw(mWindow), static_cast<int>(width), static_cast<int>(height));
}
void Window::iconify() { glfwIconifyWindow(glfw(mWindow)); }
void Window::restore() { glfwRestoreWindow(glfw(mWindow)); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(glfw(mWindow), title.c_str()); }

void Window::initImGui() {
    ImGui_ImplGlfw_InitForVulkan(glfw(mWindow), true);
    mImGui = true;
}

void Window::shutdownImGui() {
    if (mImGui) ImGui_ImplGlfw_Shutdown();
    mImGui = false;
}

void Window::newImGuiFrame() {
    if (mImGui) ImGui_ImplGlfw_NewFrame();
}

} // namespace penumbra
