// SPDX-License-Identifier: MIT
#include "render/shader/CompilerProcess.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace penumbra {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kMaxOutput = size_t(512) << 20; // far above any real shader; guards a runaway child

bool writeAll(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data += n;
        size -= static_cast<size_t>(n);
    }
    return true;
}

// Output frame: a 64-bit length, then the bytes; a child that dies mid-write leaves a short frame.
[[noreturn]] void runChild(int fd, const std::function<std::string()>& work) {
    // The parent may have crash handlers or blocked signals; a fault here must end this process only.
    for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGTRAP, SIGPIPE}) std::signal(sig, SIG_DFL);
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_UNBLOCK, &all, nullptr);
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore);
    const std::string out = work();
    const uint64_t size = out.size();
    const bool ok =
        writeAll(fd, reinterpret_cast<const char*>(&size), sizeof size) && writeAll(fd, out.data(), out.size());
    _exit(ok ? 0 : 3);
}

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

} // namespace

ChildRun runInChildProcess(const std::function<std::string()>& work, std::chrono::milliseconds timeout) {
    ChildRun run;
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) {
        run.detail = errnoText("pipe");
        return run;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        run.detail = errnoText("fork");
        close(fds[0]);
        close(fds[1]);
        return run;
    }
    if (pid == 0) {
        close(fds[0]);
        runChild(fds[1], work);
    }
    close(fds[1]);

    std::string bytes;
    bool eof = false, timedOut = false, readFailed = false;
    const auto deadline = Clock::now() + timeout;
    char buffer[64 * 1024];
    while (!eof) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) {
            timedOut = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, INT_MAX)));
        if (ready < 0 && errno != EINTR) {
            run.detail = errnoText("poll");
            readFailed = true;
            break;
        }
        if (ready <= 0) continue;
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            run.detail = errnoText("read");
            readFailed = true;
            break;
        }
        if (n == 0) eof = true;
        bytes.append(buffer, static_cast<size_t>(n));
        if (bytes.size() > kMaxOutput) {
            run.detail = "the compiler process wrote more than 512 MiB";
            readFailed = true;
            break;
        }
    }
    close(fds[0]);
    if (!eof) kill(pid, SIGKILL);
    // EOF means the child closed its end by exiting, so this wait is short.
    int status = 0;
    bool reaped = true;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno == EINTR) continue;
        reaped = false; // ECHILD: SIGCHLD is ignored, so the status is lost; judge by the output
        break;
    }

    uint64_t size = 0;
    const bool complete = bytes.size() >= sizeof size &&
                          (std::memcpy(&size, bytes.data(), sizeof size), bytes.size() - sizeof size == size);
    if (timedOut) {
        run.status = ChildRun::Status::TimedOut;
    } else if (readFailed) {
        run.status = ChildRun::Status::ReadFailed;
    } else if (reaped && WIFSIGNALED(status)) {
        run.status = ChildRun::Status::Crashed;
        run.signal = WTERMSIG(status);
    } else if (complete && (!reaped || (WIFEXITED(status) && WEXITSTATUS(status) == 0))) {
        run.status = ChildRun::Status::Finished;
        run.output = bytes.substr(sizeof size);
    } else {
        run.status = ChildRun::Status::Exited;
        run.exitCode = reaped && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    return run;
}

std::string signalName(int signal) {
    switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGTRAP: return "SIGTRAP";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGPIPE: return "SIGPIPE";
    default: return "signal " + std::to_string(signal);
    }
}

} // namespace penumbra
