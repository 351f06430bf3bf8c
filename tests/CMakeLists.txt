# SPDX-License-Identifier: MIT
set(PENUMBRA_TEST_ENV
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "LP_NUM_THREADS=2"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime"
  "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
  "PENUMBRA_TEST_OUT=${CMAKE_BINARY_DIR}/test-out"
  "PENUMBRA_GOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden"
  "PENUMBRA_BIN=$<TARGET_FILE:penumbra>")
# Sanitizer builds: LeakSanitizer ignores leaks inside the driver stack (tools/lsan-suppressions.txt
# says which and why; support/KeepModulesLoaded.cpp keeps those libraries nameable) and any UBSan
# report fails the test. The preloaded module comes before the ASan runtime, hence the option.
if(PENUMBRA_SANITIZE)
  add_library(penumbra_keep_modules_loaded MODULE support/KeepModulesLoaded.cpp)
  target_compile_options(penumbra_keep_modules_loaded PRIVATE -fno-sanitize=all)
  target_link_options(penumbra_keep_modules_loaded PRIVATE -fno-sanitize=all)
  list(APPEND PENUMBRA_TEST_ENV
    "LD_PRELOAD=$<TARGET_FILE:penumbra_keep_modules_loaded>"
    "ASAN_OPTIONS=verify_asan_link_order=0"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/lsan-suppressions.txt:print_suppressions=0"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime ${CMAKE_BINARY_DIR}/test-out)

# penumbra_add_test(NAME <name> SOURCES <files...> LIBS <libs...> [TIMEOUT s])
function(penumbra_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main penumbra_warnings)
  # One ctest entry per executable: gtest_discover_tests would split the ENVIRONMENT list.
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} --gtest_color=no)
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${PENUMBRA_TEST_ENV}")
  if(PENUMBRA_SANITIZE)
    add_dependencies(${T_NAME} penumbra_keep_modules_loaded)
  endif()
endfunction()

add_library(penumbra_test_support STATIC
  support/ImageCompare.cpp
  support/CpuShading.cpp
)
target_include_directories(penumbra_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_test_support PUBLIC penumbra_core PRIVATE penumbra_warnings)

penumbra_add_test(NAME penumbra_core_tests LIBS penumbra_core penumbra_test_support SOURCES
  core/HandlePoolTests.cpp
  core/ParameterRegistryTests.cpp
  core/PhysicalCameraTests.cpp
  core/ImageTests.cpp
  assets/GltfLoaderTests.cpp assets/GltfHostileFileTests.cpp assets/GltfHostileDataTests.cpp
  assets/GltfVersionTests.cpp
  core/GerstnerTests.cpp
  hierarchy/ComponentPoolTests.cpp
  hierarchy/HierarchyContextTests.cpp
  hierarchy/PrimitivesTests.cpp
  support/ImageCompareTests.cpp
  support/CpuShadingTests.cpp
)

penumbra_add_test(NAME penumbra_app_tests LIBS penumbra_engine SOURCES
  app/CommandLineTests.cpp
)

penumbra_add_test(NAME penumbra_reference_tests LIBS penumbra_reference OpenEXR::OpenEXR SOURCES
  reference/BvhTests.cpp
  reference/ReferenceRendererTests.cpp
  reference/ImageMetricsTests.cpp
  reference/PathTracerTests.cpp
  reference/PathTracerMaterialTests.cpp
  reference/ExrWriterTests.cpp
  reference/BrdfTests.cpp
  reference/MetallicRoughnessTests.cpp
  reference/ReferenceCacheTests.cpp reference/EnvironmentMapTests.cpp
  reference/AtmosphereReferenceTests.cpp reference/AtmosphereMonteCarloTests.cpp reference/IblReferenceTests.cpp
)
# Not a test: times the path tracer on a copy of the default scene (see the file's header).
add_executable(penumbra_pathtracer_bench reference/PathTracerBench.cpp)
target_link_libraries(penumbra_pathtracer_bench PRIVATE penumbra_reference penumbra_warnings)
# Not a test: the physical sky table's error against its size and cost (docs/path-tracer.md).
add_executable(penumbra_skytable_bench reference/SkyTableBench.cpp)
target_link_libraries(penumbra_skytable_bench PRIVATE penumbra_reference penumbra_warnings)

include(${CMAKE_CURRENT_LIST_DIR}/GpuTests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/fuzz/Replay.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/soak/Soak.cmake)
