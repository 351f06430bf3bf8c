#!/usr/bin/env bash
# Re-renders the golden images in tests/golden/ with the current renderer (lavapipe).
# Review the new images (git diff, an image viewer) before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target penumbra_render_tests -j2
mkdir -p build/xdg-runtime
VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json \
LP_NUM_THREADS=2 XDG_RUNTIME_DIR="$PWD/build/xdg-runtime" PENUMBRA_GOLDEN_DIR="$PWD/tests/golden" \
PENUMBRA_UPDATE_GOLDENS=1 ./build/tests/penumbra_render_tests --gtest_filter='GoldenImage.*'
git status --short tests/golden
