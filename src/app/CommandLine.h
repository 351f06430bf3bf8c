// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// Process exit codes, as documented by commandLineUsage().
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1; // runtime failure: scene, device, rendering, screenshot
inline constexpr int kExitUsage = 2;   // bad command line, including a rejected --set
inline constexpr int kExitValidation = 3; // the validation layer reported at least one message
inline constexpr int kExitInterrupted = 4; // stopped by SIGTERM or SIGINT (after a recovery autosave)
inline constexpr int kExitDeviceLost = 5;   // the GPU device was lost (after a recovery autosave)
inline constexpr int kExitOutOfMemory = 6;  // GPU or host memory ran out (after a recovery autosave)

inline constexpr uint32_t kMaxImageDimension = 16384;
inline constexpr uint32_t kMaxFrames = 10'000'000;

struct CommandLineOptions {
    std::string scene = "default"; // built-in name or a .json/.gltf/.glb path
    bool saveProfile = false;      // --bench quality --save-profile
    bool headless = false;
    uint32_t width = 1280, height = 720;
    bool sizeGiven = false;
    std::optional<uint32_t> frames;
    std::optional<double> time; // finite seconds
    std::string screenshot;     // empty, or a path ending in .png (any case)
    bool ui = false;
    bool validation = false;
    std::string device; // substring of the GPU name; empty: default choice
    // In command-line order; keys are non-empty, values unchecked (the registry validates them).
    std::vector<std::pair<std::string, std::string>> sets;
    bool listScenes = false, listDevices = false, help = false;
    std::string bench; // experiment name, "list" or "all"; empty: no bench
    std::string out = "out/bench";
    bool quick = false;
};

// argv[0] is the program. Accepts "--flag value" and "--flag=value"; "-h" means --help.
// Every problem (unknown flag, positional argument, missing or malformed value, a single-use
// flag repeated) is an Error naming the flag and the offending text.
Result<CommandLineOptions> parseCommandLine(int argc, const char* const* argv);

// The --help text: every flag with a one-line description, the exit codes and examples.
std::string commandLineUsage();

} // namespace penumbra
