// SPDX-License-Identifier: MIT
// Replays the fuzz seeds and the minimised crashers through the fuzz targets' code. Seeds named
// ok-* must load, bad-* must be refused with a message; every file must keep the engine's promises.
#include "FuzzTargets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace penumbra::fuzz {
namespace {

namespace fs = std::filesystem;

struct TargetInfo {
    const char* name;
    FuzzTarget run;
};

constexpr TargetInfo kTargets[] = {
    {"gltf", fuzzGltf},
    {"glb", fuzzGlb},
    {"image", fuzzImage},
    {"scene", fuzzScene},
};

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Regular files of `folder`, sorted, without the README.md that documents them.
std::vector<fs::path> inputs(const fs::path& folder) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

FuzzOutcome runFile(const char* target, const fs::path& path) {
    for (const TargetInfo& info : kTargets) {
        if (std::string(info.name) == target) {
            const std::vector<uint8_t> bytes = readBytes(path);
            return info.run(bytes.data(), bytes.size());
        }
    }
    ADD_FAILURE() << "no fuzz target " << target;
    return {};
}

FuzzOutcome runSeed(const char* target, const std::string& file) {
    return runFile(target, fs::path(PENUMBRA_FUZZ_DIR) / "corpus" / target / file);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FuzzReplay, EverySeedKeepsThePromisesItsNameMakes) {
    for (const TargetInfo& info : kTargets) {
        const std::vector<fs::path> files = inputs(fs::path(PENUMBRA_FUZZ_DIR) / "corpus" / info.name);
        EXPECT_GE(files.size(), 3u) << "seeds for " << info.name;
        for (const fs::path& path : files) {
            SCOPED_TRACE(path.string());
            const std::vector<uint8_t> bytes = readBytes(path);
            const FuzzOutcome outcome = info.run(bytes.data(), bytes.size());
            EXPECT_EQ(outcome.broken, "");
            const std::string name = path.filename().string();
            if (name.rfind("ok-", 0) == 0) {
                EXPECT_TRUE(outcome.accepted) << outcome.error;
                EXPECT_EQ(outcome.error, "");
            } else if (name.rfind("bad-", 0) == 0) {
                EXPECT_FALSE(outcome.accepted);
                EXPECT_NE(outcome.error, "");
            } else {
                ADD_FAILURE() << "seed names start with ok- or bad-";
            }
        }
    }
}

// open-* files are known, unfixed bugs (regressions/README.md): they must still reproduce, so that
// the fix shows up here as a failure that asks for the file to be renamed fixed-*.
TEST(FuzzReplay, EveryRegressionReturnsAndOpenOnesStillReproduce) {
    for (const TargetInfo& info : kTargets) {
        for (const fs::path& path : inputs(fs::path(PENUMBRA_FUZZ_DIR) / "regressions" / info.name)) {
            SCOPED_TRACE(path.string());
            const std::vector<uint8_t> bytes = readBytes(path);
            const FuzzOutcome outcome = info.run(bytes.data(), bytes.size());
            if (path.filename().string().rfind("open-", 0) == 0) {
                EXPECT_NE(outcome.broken, "") << "fixed? rename it fixed-* and update regressions/README.md";
            } else {
                EXPECT_EQ(outcome.broken, "");
            }
        }
    }
}

TEST(FuzzReplay, RefusalsNameTheCause) {
    EXPECT_TRUE(contains(runSeed("gltf", "bad-uri-outside-folder.gltf").error, "outside the model folder"));
    EXPECT_TRUE(contains(runSeed("gltf", "bad-missing-asset.gltf").error, "input.gltf: \"asset\""));
    EXPECT_TRUE(contains(runSeed("gltf", "bad-asset-version-1.gltf").error, "input.gltf: asset.version \"1.0\""));
    EXPECT_TRUE(contains(runSeed("glb", "bad-version-1.glb").error, "input.glb:"));
    EXPECT_TRUE(contains(runSeed("image", "bad-hdr-zero-run.hdr").error, "unrecognised format"));
    EXPECT_TRUE(contains(runSeed("image", "bad-not-an-image.txt").error, "unrecognised format"));
    EXPECT_TRUE(contains(runSeed("image", "bad-too-wide.png").error, "100000"));
    EXPECT_TRUE(contains(runSeed("scene", "bad-unknown-setting.json").error, "/settings/sun.elevaton"));
    EXPECT_TRUE(contains(runSeed("scene", "bad-syntax.json").error, "input.json:"));
}

TEST(FuzzReplay, EmptyInputIsRefusedEverywhere) {
    const uint8_t nothing = 0;
    for (const TargetInfo& info : kTargets) {
        SCOPED_TRACE(info.name);
        const FuzzOutcome outcome = info.run(&nothing, 0);
        EXPECT_FALSE(outcome.accepted);
        EXPECT_NE(outcome.error, "");
        EXPECT_EQ(outcome.broken, "");
    }
}

} // namespace
} // namespace penumbra::fuzz
