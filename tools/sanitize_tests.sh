#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the CPU and input tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DPENUMBRA_SANITIZE=ON, RelWithDebInfo) in build-asan/ and runs them through ctest with leak
# detection on and UBSan fatal. The GPU tests are left out here: lavapipe and the validation layer
# are not instrumented, and they make the run about 40 minutes of compiling longer.
# `--all` builds and runs the whole suite instead, in build-asan-full/; ctest then preloads
# tests/support/KeepModulesLoaded.cpp and applies tools/lsan-suppressions.txt (tests/CMakeLists.txt).
# docs/fuzzing.md, "Soak and sanitizers"; docs/reliability.md, "Sanitizers".
#
#   tools/sanitize_tests.sh [--all]  PENUMBRA_SANITIZE_JOBS=N  parallel compile jobs (default 2)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
# -O1 -g1 (line tables for the reports' stack traces) compiles in half the time of -O2 -g.
flags="-O1 -g1 -DNDEBUG"
tests=(penumbra_core_tests penumbra_reference_tests penumbra_fuzz_replay_tests penumbra_app_tests)

if [[ ${1:-} == --all ]]; then
  build="$root/build-asan-full"
  cmake -S "$root" -B "$build" -DPENUMBRA_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
  cmake --build "$build" -j"${PENUMBRA_SANITIZE_JOBS:-2}"
  cd "$build"
  exec ctest --output-on-failure -j"${PENUMBRA_SANITIZE_JOBS:-2}"
fi

cmake -S "$root" -B "$build" -DPENUMBRA_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
cmake --build "$build" -j"${PENUMBRA_SANITIZE_JOBS:-2}" --target "${tests[@]}"

regex="^($(IFS='|'; echo "${tests[*]}"))\$"
cd "$build"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"${PENUMBRA_SANITIZE_JOBS:-2}" -R "$regex"
