// SPDX-License-Identifier: MIT
#pragma once
#include "bench/BenchTypes.h"
#include "penumbra/core/Log.h"

namespace penumbra {

// `penumbra --bench`: runs one experiment (or all, or lists them), writes DIR/NAME.csv and
// DIR/NAME.png (gnuplot) and prints progress. Returns the process exit code.
int runBench(const BenchOptions& options, Log& log);

} // namespace penumbra
