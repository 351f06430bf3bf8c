// SPDX-License-Identifier: MIT
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <string>

namespace penumbra::test {

struct ChildResult {
    bool finished = false; // exited normally within the deadline
    int signal = 0;        // what ended it otherwise (SIGALRM: the deadline)
    std::string output;    // what `work` returned
};

// Runs `work` in a forked child that SIGALRM ends after `seconds`, so that code which may hang
// fails its test instead of stalling the suite. The child must not touch gtest state.
inline ChildResult runWithDeadline(const std::function<std::string()>& work, unsigned seconds) {
    ChildResult result;
    int fds[2];
    if (::pipe(fds) != 0) return result;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::signal(SIGALRM, SIG_DFL);
        ::alarm(seconds);
        const std::string out = work();
        const bool sent = ::write(fds[1], out.data(), out.size()) == ssize_t(out.size());
        ::_exit(sent ? 0 : 1);
    }
    ::close(fds[1]);
    char buffer[4096];
    for (ssize_t n; pid > 0 && (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) result.output.append(buffer, size_t(n));
    ::close(fds[0]);
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, 0) == pid) {
        result.finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    }
    return result;
}

} // namespace penumbra::test
