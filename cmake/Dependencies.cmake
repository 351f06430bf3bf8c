# Debian bookworm packages only (see docs/building.md). Nothing is downloaded.
find_package(Threads REQUIRED)          # must precede glslang (its config needs Threads::Threads)
find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)  # Debian's spirv-tools: static only, target SPIRV-Tools-static
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
# The path-traced reference (src/reference): Embree 3 ray casting, oneTBB threads, OpenEXR output.
find_package(embree 3 REQUIRED)          # target embree, header <embree3/rtcore.h>
find_package(TBB REQUIRED)               # target TBB::tbb
find_package(OpenEXR REQUIRED)           # target OpenEXR::OpenEXR, <ImfRgbaFile.h>
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(PENUMBRA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
