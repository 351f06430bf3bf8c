// SPDX-License-Identifier: MIT
#include "app/ShutdownSignal.h"

#include <csignal>

namespace penumbra {
namespace {

volatile std::sig_atomic_t gSignal = 0;

extern "C" void onShutdownSignal(int signal) { gSignal = signal; }

} // namespace

void installShutdownSignalHandlers() {
    struct sigaction action {};
    action.sa_handler = onShutdownSignal;
    sigemptyset(&action.sa_mask);
    // A second signal while shutting down kills the process as usual.
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
}

bool shutdownRequested() { return gSignal != 0; }
int shutdownSignal() { return int(gSignal); }

} // namespace penumbra
