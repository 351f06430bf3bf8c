// SPDX-License-Identifier: MIT
#pragma once
#include <chrono>
#include <functional>
#include <string>

namespace penumbra {

// How a child run ended. Only Finished carries output.
struct ChildRun {
    enum class Status { Finished, Crashed, Exited, TimedOut, StartFailed, ReadFailed };
    Status status = Status::StartFailed;
    std::string output; // what `work` returned (Finished)
    int signal = 0;     // the signal that ended the child (Crashed)
    int exitCode = 0;   // its exit code (Exited: non-zero, or zero without complete output)
    std::string detail; // errno text (StartFailed, ReadFailed)
};

// Runs `work` in a child made with fork(): the child calls it, writes the returned bytes to a
// pipe and _exit()s (no destructors, atexit handlers or stdio flushes of the parent's state run
// there). The parent reads them, enforcing `timeout` on the whole run; a child still running then
// is killed with SIGKILL and reaped. Core dumps are off in the child and the fatal signals reset
// to their defaults, so a crash ends only the child.
// Threads: fork() copies only the calling thread. Call this from the thread that does all the
// engine's glslang work (the main thread); `work` must not need locks that other threads may hold
// at the fork (glibc's malloc is safe after fork; the engine's Log is not: do not log in `work`).
ChildRun runInChildProcess(const std::function<std::string()>& work, std::chrono::milliseconds timeout);

// "SIGSEGV" for SIGSEGV and so on; "signal N" for an unnamed one.
std::string signalName(int signal);

} // namespace penumbra
