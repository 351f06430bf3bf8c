// SPDX-License-Identifier: MIT
// Fuzz builds only: the implementations of Debian's tinygltf 2.7.0 and stb_image headers, compiled
// here with the fuzzer's instrumentation so that coverage and ASan reach into them.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

// After tiny_gltf.h, which includes stb_image.h for its declarations only.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
