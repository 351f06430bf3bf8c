# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(penumbra VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PENUMBRA_BUILD_TESTS "Build the test executables" ON)
option(PENUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PENUMBRA_FUZZ "Build libFuzzer targets (clang)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Sanitize.cmake)
include(cmake/Fuzz.cmake)

add_subdirectory(src)
if(PENUMBRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PENUMBRA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
