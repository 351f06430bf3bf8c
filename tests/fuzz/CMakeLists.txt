# SPDX-License-Identifier: MIT
# libFuzzer targets (docs/fuzzing.md), added by the top-level CMakeLists.txt with PENUMBRA_FUZZ=ON;
# cmake/Fuzz.cmake has already put the sanitizer and coverage flags on every library.
option(PENUMBRA_FUZZ_INSTRUMENT_DEPS
  "Link instrumented copies of tinygltf and stb_image (same Debian headers) over the prebuilt .so files" ON)

# parseScene and its helpers are in penumbra_engine_objects, which also holds the Vulkan renderer:
# build just the CPU-side scene files, taken from the engine's own source list.
include(${PROJECT_SOURCE_DIR}/src/EngineSources.cmake)
set(fuzz_scene_sources ${PENUMBRA_ENGINE_SOURCES})
list(FILTER fuzz_scene_sources INCLUDE REGEX
  "/(scene/(JsonDocument|JsonObjectReader|SceneParser|SceneEntityParser|SceneSerializer|SceneSettings)|app/SettingsBinding)\\.cpp$")
add_library(penumbra_fuzz_scene STATIC ${fuzz_scene_sources})
target_include_directories(penumbra_fuzz_scene PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penumbra_fuzz_scene PUBLIC penumbra_core PRIVATE nlohmann_json::nlohmann_json penumbra_warnings)

add_library(penumbra_fuzz_targets STATIC FuzzTargets.cpp)
target_include_directories(penumbra_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_fuzz_targets PUBLIC penumbra_fuzz_scene penumbra_core PRIVATE penumbra_warnings)

if(PENUMBRA_FUZZ_INSTRUMENT_DEPS)
  # Definitions in the executable take precedence over libtinygltf.so / libstb.so, so the engine
  # runs this copy; the ASan only, since UBSan reports inside the libraries are not ours to fix.
  add_library(penumbra_fuzz_deps OBJECT FuzzDependencies.cpp)
  target_link_libraries(penumbra_fuzz_deps PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json)
  target_compile_options(penumbra_fuzz_deps PRIVATE -fno-sanitize=undefined -w)
endif()

foreach(name IN ITEMS Gltf Glb Image Scene)
  string(TOLOWER ${name} lower)
  add_executable(fuzz_${lower} Fuzz${name}.cpp)
  target_link_libraries(fuzz_${lower} PRIVATE penumbra_fuzz_targets penumbra_warnings)
  if(PENUMBRA_FUZZ_INSTRUMENT_DEPS)
    target_link_libraries(fuzz_${lower} PRIVATE penumbra_fuzz_deps)
  endif()
  target_link_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${lower} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
