// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace penumbra {

enum class Key : uint8_t { W, A, S, D, Q, E, LeftShift, Space, Escape, Tab, F1, F2, F5, F12, Count };
enum class MouseButton : uint8_t { Left, Right, Middle, Count };

struct WindowConfig {
    std::string title = "Penumbra";
    uint32_t width = 1280;
    uint32_t height = 720;
};

// A GLFW window with its input state. All of GLFW (except the Vulkan surface glue) lives in
// Window.cpp. One per process: GLFW itself is process-global; main thread only.
// penumbra-headless links WindowHeadless.cpp instead: create() fails, displayAvailable() is false.
class Window {
public:
    // Fails when there is no display or GLFW cannot start.
    static Result<std::unique_ptr<Window>> create(const WindowConfig& config, Log& log);
    // True when a display is reachable (DISPLAY or WAYLAND_DISPLAY set).
    static bool displayAvailable();
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void pollEvents();
    // Blocks until an event arrives (used while minimised, so the loop does not spin).
    void waitEvents();
    bool shouldClose() const;
    void requestClose();

    uint32_t framebufferWidth() const;
    uint32_t framebufferHeight() const;
    bool minimized() const;
    // True once after the framebuffer size changed.
    bool consumeResized();

    bool keyDown(Key key) const;
    bool keyPressed(Key key) const; // went down during the last pollEvents()
    bool mouseDown(MouseButton button) const;
    glm::vec2 mouseDelta() const { return mMouseDelta; }
    float scrollDelta() const { return mScrollDelta; }
    // True when ImGui wants the mouse/keyboard (camera input is ignored then).
    bool uiCapturesMouse() const;
    bool uiCapturesKeyboard() const;

    // Drive the window from tests.
    void setSize(uint32_t width, uint32_t height);
    void iconify();
    void restore();
    void setTitle(const std::string& title);

    // ImGui platform backend (the caller owns the ImGui context).
    void initImGui();
    void shutdownImGui();
    void newImGuiFrame();

    void* nativeHandle() const { return mWindow; }

private:
    Window() = default;
    void* mWindow = nullptr; // GLFWwindow*
    bool mResized = false;
    bool mImGui = false;
    bool mKeyPrev[static_cast<int>(Key::Count)] = {};
    bool mKeyNow[static_cast<int>(Key::Count)] = {};
    glm::dvec2 mLastMouse{0.0};
    bool mHaveMouse = false;
    glm::vec2 mMouseDelta{0.0f};
    float mScrollAccum = 0.0f;
    float mScrollDelta = 0.0f;
    friend struct WindowCallbacks;
};

} // namespace penumbra
