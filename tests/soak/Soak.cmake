# SPDX-License-Identifier: MIT
# The soak test (RELIABILITY.md E7, docs/fuzzing.md): thousands of headless frames with validation
# on; PENUMBRA_SOAK_FRAMES sets the frame count. Included from tests/CMakeLists.txt.
penumbra_add_test(NAME penumbra_soak_tests TIMEOUT 900 LIBS penumbra_engine penumbra_test_support SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/SoakTests.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../support/HeadlessFixture.cpp
)
