# SPDX-License-Identifier: MIT
# Runs every file of tests/fuzz/corpus and tests/fuzz/regressions through the fuzz targets' code
# in the normal build (docs/fuzzing.md); included from tests/CMakeLists.txt.
penumbra_add_test(NAME penumbra_fuzz_replay_tests TIMEOUT 60 LIBS penumbra_engine SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/FuzzReplayTests.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FuzzTargets.cpp
)
target_compile_definitions(penumbra_fuzz_replay_tests PRIVATE PENUMBRA_FUZZ_DIR="${CMAKE_CURRENT_LIST_DIR}")
