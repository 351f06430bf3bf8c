#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The GPU tests again with the Khronos layer's synchronisation validation, then (render, lights
# and model tests) with GPU-assisted validation, each a run of its own: any message fails a test
# as in `make test`. The layer reads the feature from VK_LAYER_ENABLES. Needs a configured build/
# (make test). Usage: tools/validation_jobs.sh [BUILD_DIR]
set -euo pipefail
build=${1:-"$(cd "$(dirname "$0")/.." && pwd)/build"}
cd "$build"
gpu_tests='^penumbra_(render|window|cli|scene|bench|model|editor|lights)_tests$'
echo "== synchronisation validation"
VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT ctest --output-on-failure -R "$gpu_tests"
echo "== GPU-assisted validation"
VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_EXT ctest --output-on-failure -R '^penumbra_(render|lights|model)_tests$'
