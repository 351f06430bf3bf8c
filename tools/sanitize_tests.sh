#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the CPU and input tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DPENUMBRA_SANITIZE=ON, RelWithDebInfo) in build-asan/ and runs them through ctest with leak
# detection on and UBSan fatal. The GPU tests are left out: lavapipe and the validation layer are
# not instrumented, and their own allocations would drown the engine's in LeakSanitizer's report.
# docs/fuzzing.md, "Soak and sanitizers".
#
#   tools/sanitize_tests.sh          PENUMBRA_SANITIZE_JOBS=N  parallel compile jobs (default 2)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
tests=(penumbra_core_tests penumbra_reference_tests penumbra_fuzz_replay_tests penumbra_app_tests)

cmake -S "$root" -B "$build" -DPENUMBRA_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"${PENUMBRA_SANITIZE_JOBS:-2}" --target "${tests[@]}"

regex="^($(IFS='|'; echo "${tests[*]}"))\$"
cd "$build"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -R "$regex"
