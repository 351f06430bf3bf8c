// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>

namespace penumbra {

// A private Xvfb server for windowed tests. While alive, DISPLAY names it and WAYLAND_DISPLAY is
// unset (so GLFW picks X11); both are restored on destruction, which also stops the server
// (SIGTERM, then SIGKILL after 2 s). Destroy every window using it first. Not thread-safe: it
// edits the process environment.
class XvfbServer {
public:
    // Starts Xvfb on a display number it picks itself (-displayfd) and waits up to 10 s until it
    // accepts connections. Fails, with Xvfb's own output where there is any, when Xvfb is not
    // installed or does not come up.
    static Result<std::unique_ptr<XvfbServer>> start(uint32_t width = 1280, uint32_t height = 1024);
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;

    // ":N"
    const std::string& display() const { return mDisplay; }

private:
    XvfbServer() = default;
    void stop();

    pid_t mPid = -1;
    std::string mDisplay;
    std::string mLogPath;
    std::optional<std::string> mOldDisplay;
    std::optional<std::string> mOldWaylandDisplay;
    bool mEnvironmentSet = false;
};

} // namespace penumbra
