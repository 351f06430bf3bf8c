#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The GPU tests again with the Khronos layer's synchronisation validation, then (render, lights
# and model tests) with GPU-assisted validation, each a run of its own: any message fails a test
# as in `make test`. The layer reads the feature from VK_LAYER_ENABLES. Needs a configured build/
# (make test). Usage: tools/validation_jobs.sh [BUILD_DIR]   PENUMBRA_TEST_JOBS=N (default 2)
set -euo pipefail
build=${1:-"$(cd "$(dirname "$0")/.." && pwd)/build"}
jobs=${PENUMBRA_TEST_JOBS:-2} # test binaries at once
cd "$build"
gpu_tests='^penumbra_(render|window|cli|scene|bench|model|editor|lights)_tests$'
echo "== synchronisation validation"
VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT ctest --output-on-failure -j"$jobs" -R "$gpu_tests"
echo "== GPU-assisted validation"
VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_EXT ctest --output-on-failure -j"$jobs" -R '^penumbra_(render|lights|model)_tests$'
