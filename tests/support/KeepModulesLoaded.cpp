// SPDX-License-Identifier: MIT
// Preloaded into the tests of sanitizer builds (tests/CMakeLists.txt), itself built without
// sanitizers: dlclose() does nothing. The Vulkan loader unloads the driver and the layers at
// vkDestroyInstance; after that LeakSanitizer names every frame in them "<unknown module>", so
// tools/lsan-suppressions.txt could not tell a driver's leak from ours. Kept mapped until exit,
// they are named.
extern "C" int dlclose(void*) { return 0; }
