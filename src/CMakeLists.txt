# SPDX-License-Identifier: MIT
# penumbra_core: core + hierarchy, no Vulkan, GLFW or glslang (CPU tests link only this).
add_library(penumbra_core STATIC
  core/Log.cpp
  core/Gerstner.cpp
  core/MeshData.cpp
  core/Image.cpp
  core/ParameterRegistry.cpp
  hierarchy/HierarchyContext.cpp
  hierarchy/Primitives.cpp
)
target_include_directories(penumbra_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(penumbra_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(penumbra_core PUBLIC glm::glm PRIVATE PkgConfig::STB penumbra_warnings)

include(${CMAKE_CURRENT_LIST_DIR}/EngineSources.cmake)
add_library(penumbra_engine STATIC ${PENUMBRA_ENGINE_SOURCES})
target_include_directories(penumbra_engine PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders/include)
target_compile_definitions(penumbra_engine PUBLIC
  PENUMBRA_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  PENUMBRA_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(penumbra_engine
  PUBLIC penumbra_core
  PRIVATE Vulkan::Vulkan glfw glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          PkgConfig::IMGUI nlohmann_json::nlohmann_json Threads::Threads penumbra_warnings)

add_executable(penumbra main.cpp)
target_link_libraries(penumbra PRIVATE penumbra_engine penumbra_warnings)
set_target_properties(penumbra PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
