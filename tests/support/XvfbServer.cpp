// SPDX-License-Identifier: MIT
#include "support/XvfbServer.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>
#include <vector>

namespace penumbra {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStartTimeout = std::chrono::seconds(10);
constexpr auto kStopGrace = std::chrono::seconds(2);
constexpr auto kPollInterval = std::chrono::milliseconds(10);
constexpr size_t kLogTailChars = 2000;

class UniqueFd {
public:
    explicit UniqueFd(int fd = -1) : mFd(fd) {}
    ~UniqueFd() { reset(); }
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    int get() const { return mFd; }
    void reset() {
        if (mFd >= 0) close(mFd);
        mFd = -1;
    }

private:
    int mFd;
};

std::optional<std::string> findExecutable(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

std::optional<std::string> getEnv(const char* name) {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
}

void restoreEnv(const char* name, const std::optional<std::string>& value) {
    if (value) setenv(name, value->c_str(), 1);
    else unsetenv(name);
}

std::string logTail(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.size() > kLogTailChars) text = "..." + text.substr(text.size() - kLogTailChars);
    return text.empty() ? std::string("(no output)") : text;
}

// Sends the first X11 connection-setup bytes with a protocol version no server accepts: any reply
// proves a live server behind the socket, and a client refused this way never counts as one (the
// last client leaving resets the server).
bool answersHandshake(int fd) {
    const uint8_t prefix[12] = {'l', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (send(fd, prefix, sizeof(prefix), MSG_NOSIGNAL) != ssize_t(sizeof(prefix))) return false;
    pollfd p{.fd = fd, .events = POLLIN, .revents = 0};
    if (poll(&p, 1, 1000) != 1) return false;
    uint8_t reply = 0;
    return read(fd, &reply, 1) == 1;
}

// Connects as libxcb does: the Linux abstract socket first, the socket file only when nothing
// listens there. So a server still holding the abstract name (one on its way out, whose lock file
// is already gone) makes this fail until it has exited.
bool acceptsConnections(int display) {
    const std::string path = "/tmp/.X11-unix/X" + std::to_string(display);
    for (bool abstract : {true, false}) {
        UniqueFd fd(socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
        if (fd.get() < 0) return false;
        sockaddr_un addr{};
        addr.sun_family = AF_UNIX;
        const size_t offset = abstract ? 1 : 0;
        std::memcpy(addr.sun_path + offset, path.c_str(), path.size());
        const auto length = socklen_t(offsetof(sockaddr_un, sun_path) + offset + path.size() + (abstract ? 0 : 1));
        if (connect(fd.get(), reinterpret_cast<const sockaddr*>(&addr), length) == 0) return answersHandshake(fd.get());
        if (errno != ENOENT && errno != ECONNREFUSED) return false;
    }
    return false;
}

int millisecondsLeft(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return left > 0 ? int(left) : 0;
}

// Reads the display number Xvfb writes to -displayfd once it is ready; -1 on EOF or timeout.
int readDisplayNumber(int fd, Clock::time_point deadline, std::string& why) {
    std::string text;
    while (text.find('\n') == std::string::npos) {
        pollfd p{.fd = fd, .events = POLLIN, .revents = 0};
        const int ready = poll(&p, 1, millisecondsLeft(deadline));
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0) {
            why = std::string("poll: ") + std::strerror(errno);
            return -1;
        }
        if (ready == 0) {
            why = "Xvfb did not report a display within 10 s";
            return -1;
        }
        char buffer[32];
        const ssize_t n = read(fd, buffer, sizeof(buffer));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            why = "Xvfb exited before reporting a display";
            return -1;
        }
        text.append(buffer, size_t(n));
    }
    char* end = nullptr;
    const long number = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || number < 0) {
        why = "Xvfb reported a malformed display '" + text + "'";
        return -1;
    }
    return int(number);
}

} // namespace

Result<std::unique_ptr<XvfbServer>> XvfbServer::start(uint32_t width, uint32_t height) {
    const std::optional<std::string> xvfb = findExecutable("Xvfb");
    if (!xvfb) return Error{"Xvfb is not installed (not found in PATH); install the xvfb package"};

    std::unique_ptr<XvfbServer> server(new XvfbServer());
    char logTemplate[] = "/tmp/penumbra-xvfb-XXXXXX";
    UniqueFd logFd(mkostemp(logTemplate, O_CLOEXEC));
    if (logFd.get() < 0) return Error{std::string("cannot create the Xvfb log file: ") + std::strerror(errno)};
    server->mLogPath = logTemplate;

    int displayPipe[2], execPipe[2];
    if (pipe2(displayPipe, O_CLOEXEC) != 0) return Error{std::string("pipe: ") + std::strerror(errno)};
    UniqueFd displayRead(displayPipe[0]), displayWrite(displayPipe[1]);
    if (pipe2(execPipe, O_CLOEXEC) != 0) return Error{std::string("pipe: ") + std::strerror(errno)};
    UniqueFd execRead(execPipe[0]), execWrite(execPipe[1]);

    // Everything the child needs is prepared here: after fork() only async-signal-safe calls.
    const std::string fdText = std::to_string(displayWrite.get());
    const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
    std::vector<std::string> args = {*xvfb, "-displayfd", fdText, "-screen", "0", screen, "-nolisten", "tcp"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int devNull = open("/dev/null", O_RDWR | O_CLOEXEC);
    if (devNull < 0) return Error{std::string("cannot open /dev/null: ") + std::strerror(errno)};
    UniqueFd devNullFd(devNull);
    const pid_t parent = getpid();

    const pid_t pid = fork();
    if (pid < 0) return Error{std::string("fork: ") + std::strerror(errno)};
    if (pid == 0) {
        // Take the server down with the test if the test dies without running the destructor.
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent) _exit(127);
        dup2(devNull, STDIN_FILENO);
        dup2(devNull, STDOUT_FILENO);
        dup2(logFd.get(), STDERR_FILENO);
        fcntl(displayWrite.get(), F_SETFD, 0);
        execv(argv[0], argv.data());
        const int error = errno;
        [[maybe_unused]] ssize_t ignored = write(execWrite.get(), &error, sizeof(error));
        _exit(127);
    }
    server->mPid = pid;
    displayWrite.reset();
    execWrite.reset();

    int execError = 0;
    ssize_t n;
    do n = read(execRead.get(), &execError, sizeof(execError));
    while (n < 0 && errno == EINTR);
    if (n > 0) return Error{"cannot run " + *xvfb + ": " + std::strerror(execError)};

    const auto deadline = Clock::now() + kStartTimeout;
    std::string why;
    const int display = readDisplayNumber(displayRead.get(), deadline, why);
    if (display < 0) return Error{why + "; its output:\n" + logTail(server->mLogPath)};
    while (!acceptsConnections(display)) {
        if (Clock::now() >= deadline)
            return Error{"Xvfb :" + std::to_string(display) + " does not accept connections after 10 s; its output:\n" +
                         logTail(server->mLogPath)};
        std::this_thread::sleep_for(kPollInterval);
    }

    server->mDisplay = ":" + std::to_string(display);
    server->mOldDisplay = getEnv("DISPLAY");
    server->mOldWaylandDisplay = getEnv("WAYLAND_DISPLAY");
    server->mEnvironmentSet = true;
    setenv("DISPLAY", server->mDisplay.c_str(), 1);
    unsetenv("WAYLAND_DISPLAY");
    return server;
}

XvfbServer::~XvfbServer() {
    stop();
    if (mEnvironmentSet) {
        restoreEnv("DISPLAY", mOldDisplay);
        restoreEnv("WAYLAND_DISPLAY", mOldWaylandDisplay);
    }
    if (!mLogPath.empty()) unlink(mLogPath.c_str());
}

void XvfbServer::stop() {
    if (mPid <= 0) return;
    kill(mPid, SIGTERM);
    const auto deadline = Clock::now() + kStopGrace;
    while (Clock::now() < deadline) {
        const pid_t r = waitpid(mPid, nullptr, WNOHANG);
        if (r == mPid || (r < 0 && errno != EINTR)) {
            mPid = -1;
            return;
        }
        std::this_thread::sleep_for(kPollInterval);
    }
    kill(mPid, SIGKILL);
    while (waitpid(mPid, nullptr, 0) < 0 && errno == EINTR) {
    }
    mPid = -1;
}

} // namespace penumbra
