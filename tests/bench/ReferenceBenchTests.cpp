// SPDX-License-Identifier: MIT
// `--bench reference` end to end on lavapipe: the default scene is traced, scored and written
// (EXR with the standard error, the reference PNG and the side-by-side comparison), and the
// scores say what they should: the truth is lit by the scene's physical sky (as the engine's IBL
// is), but the engine has no bounce light, so it is measurably off the ground truth; the sky's
// pixels are scored and close (both from the same atmosphere); and more samples lower the
// reference's own noise as 1/sqrt(N).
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
    EXPECT_GT(row.at("rmse_surfaces"), 0.02) << "image-based light without bounce light cannot match the ground truth";
    EXPECT_LT(row.at("rmse_surfaces"), 0.5) << "the engine and its reference disagree beyond any lighting model";
    ASSERT_TRUE(row.count("sky_share") && row.count("rmse_sky")) << "sky metrics missing from the CSV";
    EXPECT_GT(row.at("sky_share"), 0.0) << "the default view shows some sky, and it is scored";
    EXPECT_LT(row.at("rmse_sky"), row.at("rmse_surfaces")) << "the GPU sky and the CPU atmosphere disagree";
    const double noise8 = row.at("reference_noise_rms");
    ASSERT_TRUE(row.count("noise_ok") && row.count("truth_spp")) << "the noise rule's columns are missing";

    options.outDir = dir + "/more";
    std::filesystem::create_directories(options.outDir);
    options.quick = false; // 64 samples
    ASSERT_EQ(runBench(options, log), 0);
    const auto more = lastRow(options.outDir + "/reference.csv");
    const double noise64 = more.at("reference_noise_rms");
    const double samples8 = row.at("truth_spp"), samples64 = more.at("truth_spp");
    ASSERT_EQ(samples8, 8.0) << "--quick traces 8 samples and is not refined";
    ASSERT_GE(samples64, 64.0);
    EXPECT_EQ(more.at("noise_ok"), more.at("noise_over_error") < 0.1 ? 1.0 : 0.0) << "noise_ok is the rule applied";
    if (more.at("noise_ok") == 0.0) {
        EXPECT_EQ(samples64, 256.0) << "the truth stops short of the rule only at its cap";
    }
    const double expected = std::sqrt(samples64 / samples8);
    std::printf("reference noise %g -> %g spp: %.3g -> %.3g (ratio %.3g, 1/sqrt(N) says %.3g)\n", samples8, samples64,
                noise8, noise64, noise8 / noise64, expected);
    // The RMS of the per-pixel standard error is unbiased but, at 96 x 54, ruled by a few pixels:
    // the noisiest 1 % hold 40-99 % of the estimated variance (--bench convergence,
    // top1pct_variance_share), because rare paths of high value land in few pixels. One run's
    // estimate then lies within a factor ~1.7 of its expectation (docs/accuracy.md: over ten runs
    // the measured error over the estimate reads 0.60-1.31, mean 0.99), so a single ratio is
    // bounded by that spread, and never beyond it.
    EXPECT_GT(noise8 / noise64, expected / 1.7) << "noise must fall as 1/sqrt(samples), within the estimator's spread";
    EXPECT_LT(noise8 / noise64, expected * 1.7) << "noise cannot fall much faster than 1/sqrt(samples)";
    std::filesystem::remove_all(dir);
}

// The estimator behind the noise rule: the path tracer's standard error says how far its image
// is from an independent high-sample one (error_over_estimate near 1 on average, under the
// uniform and the physical sky), and the error falls with samples.
TEST(ReferenceBench, StandardErrorPredictsTheErrorUnderBothSkies) {
    std::string dir = (std::filesystem::temp_directory_path() / "penumbra-convergence-XXXXXX").string();
    ASSERT_NE(mkdtemp(dir.data()), nullptr);
    Log log;
    log.setEchoLevel(LogLevel::Error);
    BenchOptions options{.experiment = "convergence", .outDir = dir, .width = 64, .height = 36, .quick = true,
                         .validation = true, .warmupFrames = 1, .measuredFrames = 1, .scene = "default"};
    ASSERT_EQ(runBench(options, log), 0);
    std::ifstream in(dir + "/convergence.csv");
    std::string header, line;
    std::getline(in, header);
    double ratioSum = 0.0;
    int rows = 0;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const std::string csv = dir + "/one.csv";
        std::ofstream(csv) << header << "\n" << line << "\n";
        const auto r = lastRow(csv);
        ASSERT_TRUE(r.count("error_over_estimate"));
        ratioSum += r.at("error_over_estimate");
        ++rows;
    }
    ASSERT_EQ(rows, 4) << "two skies x 4 and 16 samples";
    const double mean = ratioSum / rows;
    std::printf("measured error over estimated noise, mean of %d rows: %.3f\n", rows, mean);
    // One row spreads by ~1.7x (heavy tails, above); the mean of four by less. A wrong estimator
    // (the standard deviation for the standard error, a missing sqrt) is off by 2x or more.
    EXPECT_GT(mean, 0.6);
    EXPECT_LT(mean, 1.6);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace penumbra
