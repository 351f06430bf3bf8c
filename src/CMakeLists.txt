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
  assets/GltfAccessors.cpp
  assets/GltfContainer.cpp
  assets/GltfFileAccess.cpp
  assets/GltfImageDecoder.cpp
  assets/GltfLoader.cpp
  assets/GltfMaterialBuilder.cpp
  assets/GltfMeshBuilder.cpp
  assets/GltfSceneGraph.cpp
  assets/GltfValidator.cpp
  assets/GltfVersion.cpp
  assets/MeshSanitizer.cpp
)
target_include_directories(penumbra_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(penumbra_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
# Debian's prebuilt libtinygltf.so (stb image loading compiled in, replaced at run time by
# src/assets); tiny_gltf.h includes <stb_image.h>, found through PkgConfig::STB's /usr/include/stb.
find_package(TinyGLTF CONFIG REQUIRED)
target_link_libraries(penumbra_core PUBLIC glm::glm PRIVATE PkgConfig::STB TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  penumbra_warnings)

include(${CMAKE_CURRENT_LIST_DIR}/EngineSources.cmake)
# The engine is compiled once (penumbra_engine_objects) and archived twice: penumbra_engine with
# the GLFW window (the app and every test), penumbra_engine_headless with the window stubs.
add_library(penumbra_engine_objects OBJECT ${PENUMBRA_ENGINE_SOURCES})
# Debian's glslang is built without RTTI, so UBSan's vptr check (which needs the typeinfo of
# glslang::TShader and TProgram) cannot link in the one file that uses it.
if(PENUMBRA_SANITIZE)
  set_source_files_properties(render/shader/ShaderCompiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
target_include_directories(penumbra_engine_objects PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders/include)
target_compile_definitions(penumbra_engine_objects PUBLIC
  PENUMBRA_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  PENUMBRA_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(penumbra_engine_objects
  PUBLIC penumbra_core penumbra_reference
  PRIVATE Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-static
          PkgConfig::IMGUI nlohmann_json::nlohmann_json Threads::Threads penumbra_warnings)

add_library(penumbra_window_glfw OBJECT ${PENUMBRA_WINDOW_GLFW_SOURCES})
target_include_directories(penumbra_window_glfw PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penumbra_window_glfw PUBLIC penumbra_core PRIVATE Vulkan::Vulkan glfw PkgConfig::IMGUI penumbra_warnings)

add_library(penumbra_window_none OBJECT ${PENUMBRA_WINDOW_NONE_SOURCES})
target_include_directories(penumbra_window_none PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penumbra_window_none PUBLIC penumbra_core PRIVATE Vulkan::Vulkan penumbra_warnings)

add_library(penumbra_engine STATIC)
target_link_libraries(penumbra_engine PUBLIC penumbra_engine_objects penumbra_window_glfw)
add_library(penumbra_engine_headless STATIC)
target_link_libraries(penumbra_engine_headless PUBLIC penumbra_engine_objects penumbra_window_none)

add_executable(penumbra main.cpp)
target_link_libraries(penumbra PRIVATE penumbra_engine penumbra_warnings)
set_target_properties(penumbra PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Offscreen only, no GLFW/X11 at run time: what tools/make_bundle.sh packs (docs/bundle.md).
add_executable(penumbra-headless main.cpp)
target_link_libraries(penumbra-headless PRIVATE penumbra_engine_headless penumbra_warnings)
set_target_properties(penumbra-headless PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# CPU reference renderer and image metrics: the ground truth GPU output is measured against.
add_library(penumbra_reference STATIC reference/Bvh.cpp reference/ReferenceRenderer.cpp reference/ImageMetrics.cpp
  reference/EmbreeScene.cpp reference/Brdf.cpp reference/MetallicRoughness.cpp reference/PathTracer.cpp
  reference/ExrWriter.cpp reference/ReferenceCache.cpp reference/EnvironmentMap.cpp reference/AtmosphereEnvironment.cpp
  reference/AtmosphereReference.cpp reference/AtmosphereMonteCarlo.cpp reference/IblReference.cpp reference/ErrorHeatMap.cpp
  reference/ReferenceTexture.cpp reference/MaterialPoint.cpp)
target_include_directories(penumbra_reference PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penumbra_reference PUBLIC penumbra_core Threads::Threads
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR penumbra_warnings)
