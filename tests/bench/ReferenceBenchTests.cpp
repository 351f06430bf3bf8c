// SPDX-License-Identifier: MIT
// `--bench reference` end to end on lavapipe: the default scene is traced, scored and written
// (EXR with the standard error, the reference PNG and the side-by-side comparison), and the
// scores say what they should: the engine's constant ambient misses the ground's bounce light,
// so it is measurably off the ground truth, and more samples lower the reference's own noise
// as 1/sqrt(N).
#include "bench/BenchRunner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace penumbra {
namespace {

std::map<std::string, double> lastRow(const std::string& csv) {
    std::ifstream in(csv);
    std::string header, line, row;
    std::getline(in, header);
    while (std::getline(in, line))
        if (!line.empty()) row = line;
    // The device name is quoted and holds commas: split after it.
    row = row.substr(row.find('"', 1) + 1);
    header = header.substr(header.find(',') );
    std::map<std::string, double> out;
    std::stringstream h(header), r(row);
    std::string key, value;
    std::getline(h, key, ',');
    std::getline(r, value, ',');
    while (std::getline(h, key, ',') && std::getline(r, value, ',')) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (end != value.c_str()) out[key] = v;
    }
    return out;
}

TEST(ReferenceBench, TracesScoresAndWritesTheDefaultScene) {
    std::string dir = (std::filesystem::temp_directory_path() / "penumbra-reference-XXXXXX").string();
    ASSERT_NE(mkdtemp(dir.data()), nullptr);
    Log log;
    log.setEchoLevel(LogLevel::Error);
    BenchOptions options{.experiment = "reference", .outDir = dir, .width = 96, .height = 54, .quick = true,
                         .validation = true, .warmupFrames = 1, .measuredFrames = 2, .scene = "default"};
    ASSERT_EQ(runBench(options, log), 0);
    for (const char* f : {"reference-default.exr", "reference-default.png", "reference-default-compare.png", "reference.csv"})
        EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/" + f)) << f;
    const auto row = lastRow(dir + "/reference.csv");
    ASSERT_TRUE(row.count("rmse_hdr") && row.count("reference_noise_rms")) << "metrics missing from the CSV";
    EXPECT_GT(row.at("rmse_hdr"), 0.02) << "constant ambient without bounce light cannot match the ground truth";
    EXPECT_LT(row.at("rmse_hdr"), 0.5) << "the engine and its reference disagree beyond any lighting model";
    const double noise8 = row.at("reference_noise_rms");

    options.outDir = dir + "/more";
    std::filesystem::create_directories(options.outDir);
    options.quick = false; // 64 samples
    ASSERT_EQ(runBench(options, log), 0);
    const double noise64 = lastRow(options.outDir + "/reference.csv").at("reference_noise_rms");
    EXPECT_NEAR(noise8 / noise64, std::sqrt(8.0), 0.25 * std::sqrt(8.0)) << "noise must fall as 1/sqrt(samples)";
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace penumbra
