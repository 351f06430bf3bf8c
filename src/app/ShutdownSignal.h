// SPDX-License-Identifier: MIT
#pragma once

namespace penumbra {

// SIGTERM and SIGINT ask the frame loop to stop (after a recovery autosave) instead of killing
// the process. The flag is the one process-wide state in the engine: a signal handler can reach
// nothing else.
void installShutdownSignalHandlers();
bool shutdownRequested();
int shutdownSignal(); // the signal received, 0 if none

} // namespace penumbra
