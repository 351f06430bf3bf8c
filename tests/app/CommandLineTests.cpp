// SPDX-License-Identifier: MIT
#include "app/CommandLine.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace penumbra {
namespace {

Result<CommandLineOptions> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv{"penumbra"};
    argv.insert(argv.end(), args.begin(), args.end());
    return parseCommandLine(static_cast<int>(argv.size()), argv.data());
}

CommandLineOptions parseOk(std::initializer_list<const char*> args) {
    Result<CommandLineOptions> result = parse(args);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    return result.ok() ? result.value() : CommandLineOptions{};
}

std::string parseError(std::initializer_list<const char*> args) {
    Result<CommandLineOptions> result = parse(args);
    EXPECT_FALSE(result.ok()) << "unexpectedly parsed";
    return result.ok() ? std::string() : result.error().message;
}

TEST(CommandLine, DefaultsWithNoArguments) {
    CommandLineOptions options = parseOk({});
    EXPECT_EQ(options.scene, "default");
    EXPECT_FALSE(options.headless);
    EXPECT_EQ(options.width, 1280u);
    EXPECT_EQ(options.height, 720u);
    EXPECT_FALSE(options.sizeGiven);
    EXPECT_FALSE(options.frames.has_value());
    EXPECT_FALSE(options.time.has_value());
    EXPECT_TRUE(options.screenshot.empty());
    EXPECT_FALSE(options.ui);
    EXPECT_FALSE(options.validation);
    EXPECT_TRUE(options.device.empty());
    EXPECT_TRUE(options.sets.empty());
    EXPECT_FALSE(options.listScenes || options.listDevices || options.help);
}

TEST(CommandLine, ProgramNameOnlyOrNothing) {
    const char* argv[] = {"penumbra"};
    EXPECT_TRUE(parseCommandLine(1, argv).ok());
    EXPECT_TRUE(parseCommandLine(0, nullptr).ok());
}

TEST(CommandLine, ParsesEveryFlagSeparated) {
    CommandLineOptions o = parseOk({"--scene", "models/helmet.glb", "--headless", "--size", "640x480", "--frames", "10",
                                    "--time", "2.5", "--screenshot", "out.png", "--ui", "--validation", "--device",
                                    "NVIDIA", "--set", "shadow.resolution=4096", "--list-scenes", "--list-devices",
                                    "--help"});
    EXPECT_EQ(o.scene, "models/helmet.glb");
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.width, 640u);
    EXPECT_EQ(o.height, 480u);
    EXPECT_TRUE(o.sizeGiven);
    EXPECT_EQ(o.frames, 10u);
    EXPECT_EQ(o.time, 2.5);
    EXPECT_EQ(o.screenshot, "out.png");
    EXPECT_TRUE(o.ui);
    EXPECT_TRUE(o.validation);
    EXPECT_EQ(o.device, "NVIDIA");
    ASSERT_EQ(o.sets.size(), 1u);
    EXPECT_EQ(o.sets[0].first, "shadow.resolution");
    EXPECT_EQ(o.sets[0].second, "4096");
    EXPECT_TRUE(o.listScenes);
    EXPECT_TRUE(o.listDevices);
    EXPECT_TRUE(o.help);
}

TEST(CommandLine, ParsesEqualsForm) {
    CommandLineOptions o = parseOk({"--scene=scenes/a.json", "--size=1920X1080", "--frames=1", "--time=-0.5",
                                    "--screenshot=shots/A.PNG", "--device=llvmpipe", "--set=tonemap.operator=aces"});
    EXPECT_EQ(o.scene, "scenes/a.json");
    EXPECT_EQ(o.width, 1920u);
    EXPECT_EQ(o.height, 1080u);
    EXPECT_EQ(o.frames, 1u);
    EXPECT_EQ(o.time, -0.5);
    EXPECT_EQ(o.screenshot, "shots/A.PNG");
    EXPECT_EQ(o.device, "llvmpipe");
    ASSERT_EQ(o.sets.size(), 1u);
    EXPECT_EQ(o.sets[0], (std::pair<std::string, std::string>{"tonemap.operator", "aces"}));
}

TEST(CommandLine, SceneForms) {
    EXPECT_EQ(parseOk({"--scene", "cornell"}).scene, "cornell");
    EXPECT_EQ(parseOk({"--scene", "a/b/Model.GLTF"}).scene, "a/b/Model.GLTF");
    EXPECT_EQ(parseOk({"--scene", "../scenes/x.json"}).scene, "../scenes/x.json");
    EXPECT_EQ(parseError({"--scene", "model.obj"}), "--scene: 'model.obj' is not a scene name or a .json, .gltf or .glb file");
}

TEST(CommandLine, SetsKeepOrderAndAllowRepeats) {
    CommandLineOptions o = parseOk({"--set", "a.b=1", "--set", "c=x=y", "--set", "a.b=2", "--set", " sun.color = 1,2,3 ",
                                    "--set", "empty="});
    ASSERT_EQ(o.sets.size(), 5u);
    EXPECT_EQ(o.sets[0].first, "a.b");
    EXPECT_EQ(o.sets[0].second, "1");
    EXPECT_EQ(o.sets[1].first, "c");
    EXPECT_EQ(o.sets[1].second, "x=y");
    EXPECT_EQ(o.sets[2].second, "2");
    EXPECT_EQ(o.sets[3].first, "sun.color");
    EXPECT_EQ(o.sets[3].second, "1,2,3");
    EXPECT_EQ(o.sets[4].first, "empty");
    EXPECT_EQ(o.sets[4].second, "");
}

TEST(CommandLine, ShortHelpAndRepeatedSwitches) {
    EXPECT_TRUE(parseOk({"-h"}).help);
    CommandLineOptions o = parseOk({"--ui", "--ui", "--headless", "--headless"});
    EXPECT_TRUE(o.ui);
    EXPECT_TRUE(o.headless);
}

TEST(CommandLine, NegativeTimeValueIsNotAFlag) {
    EXPECT_EQ(parseOk({"--time", "-3"}).time, -3.0);
    EXPECT_EQ(parseOk({"--time", "1e2"}).time, 100.0);
}

TEST(CommandLine, UnknownFlagSuggestsNearest) {
    EXPECT_EQ(parseError({"--hedless"}), "unknown flag '--hedless' (did you mean --headless?)");
    EXPECT_EQ(parseError({"--frame", "3"}), "unknown flag '--frame' (did you mean --frames?)");
    EXPECT_EQ(parseError({"--sise=10x10"}), "unknown flag '--sise' (did you mean --size?)");
    EXPECT_EQ(parseError({"-headless"}), "unknown flag '-headless' (did you mean --headless?)");
    EXPECT_EQ(parseError({"--wibblewobble"}), "unknown flag '--wibblewobble' (see --help)");
    EXPECT_EQ(parseError({"-x"}), "unknown flag '-x' (see --help)");
    EXPECT_NE(parseError({"--"}).find("unknown flag '--'"), std::string::npos);
}

TEST(CommandLine, RejectsPositionalArguments) {
    EXPECT_EQ(parseError({"--ui", "scene.json"}),
              "unexpected argument 'scene.json' at position 2 (options start with --; a scene is chosen with --scene NAME)");
    EXPECT_NE(parseError({"-"}).find("unexpected argument '-'"), std::string::npos);
    EXPECT_NE(parseError({""}).find("unexpected argument ''"), std::string::npos);
}

TEST(CommandLine, MissingValues) {
    EXPECT_EQ(parseError({"--scene"}), "--scene: missing value (expected NAME|FILE)");
    EXPECT_EQ(parseError({"--size", "--ui"}), "--size: missing value (expected WxH)");
    EXPECT_EQ(parseError({"--frames"}), "--frames: missing value (expected N)");
    EXPECT_EQ(parseError({"--time"}), "--time: missing value (expected SECONDS)");
    EXPECT_EQ(parseError({"--screenshot"}), "--screenshot: missing value (expected FILE.png)");
    EXPECT_EQ(parseError({"--device"}), "--device: missing value (expected SUBSTRING)");
    EXPECT_EQ(parseError({"--set"}), "--set: missing value (expected KEY=VALUE)");
    EXPECT_EQ(parseError({"--scene="}), "--scene: empty value (expected NAME|FILE)");
    EXPECT_EQ(parseError({"--device", ""}), "--device: empty value (expected SUBSTRING)");
}

TEST(CommandLine, SwitchesTakeNoValue) {
    EXPECT_EQ(parseError({"--headless=yes"}), "--headless: takes no value (got '--headless=yes')");
    EXPECT_EQ(parseError({"--help=1"}), "--help: takes no value (got '--help=1')");
}

TEST(CommandLine, RejectsBadSize) {
    EXPECT_EQ(parseError({"--size", "12x"}), "--size: '12x' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "1280"}), "--size: '1280' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "x720"}), "--size: 'x720' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "12.5x10"}), "--size: '12.5x10' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "-5x10"}), "--size: '-5x10' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "10x10x10"}), "--size: '10x10x10' is not WIDTHxHEIGHT (e.g. 1280x720)");
    EXPECT_EQ(parseError({"--size", "0x720"}), "--size: width 0 in '0x720' is out of range 1..16384");
    EXPECT_EQ(parseError({"--size", "1280x16385"}), "--size: height 16385 in '1280x16385' is out of range 1..16384");
    EXPECT_EQ(parseError({"--size", "99999999999999999999x1"}),
              "--size: width 99999999999999999999 in '99999999999999999999x1' is out of range 1..16384");
    CommandLineOptions edge = parseOk({"--size", "1x16384"});
    EXPECT_EQ(edge.width, 1u);
    EXPECT_EQ(edge.height, 16384u);
}

TEST(CommandLine, RejectsBadFrames) {
    EXPECT_EQ(parseError({"--frames", "abc"}), "--frames: 'abc' is not a positive integer");
    EXPECT_EQ(parseError({"--frames", "-1"}), "--frames: '-1' is not a positive integer");
    EXPECT_EQ(parseError({"--frames", "2.5"}), "--frames: '2.5' is not a positive integer");
    EXPECT_EQ(parseError({"--frames", "0"}), "--frames: 0 is out of range 1..10000000");
    EXPECT_EQ(parseError({"--frames", "10000001"}), "--frames: 10000001 is out of range 1..10000000");
    EXPECT_EQ(parseOk({"--frames", "10000000"}).frames, 10000000u);
}

TEST(CommandLine, RejectsBadTime) {
    EXPECT_EQ(parseError({"--time", "soon"}), "--time: 'soon' is not a finite number of seconds");
    EXPECT_EQ(parseError({"--time", "inf"}), "--time: 'inf' is not a finite number of seconds");
    EXPECT_EQ(parseError({"--time", "nan"}), "--time: 'nan' is not a finite number of seconds");
    EXPECT_EQ(parseError({"--time", "1e999"}), "--time: '1e999' is not a finite number of seconds");
    EXPECT_EQ(parseError({"--time", "2s"}), "--time: '2s' is not a finite number of seconds");
}

TEST(CommandLine, RejectsBadScreenshot) {
    EXPECT_EQ(parseError({"--screenshot", "out.jpg"}), "--screenshot: 'out.jpg' must be a file name ending in .png");
    EXPECT_EQ(parseError({"--screenshot", "out"}), "--screenshot: 'out' must be a file name ending in .png");
    EXPECT_EQ(parseError({"--screenshot", ".png"}), "--screenshot: '.png' must be a file name ending in .png");
    EXPECT_EQ(parseOk({"--screenshot", "Out.Png"}).screenshot, "Out.Png");
}

TEST(CommandLine, RejectsBadSet) {
    EXPECT_EQ(parseError({"--set", "shadow.resolution"}),
              "--set: 'shadow.resolution' is not KEY=VALUE (e.g. --set shadow.resolution=2048)");
    EXPECT_EQ(parseError({"--set", "=3"}), "--set: '=3' has an empty key (expected KEY=VALUE)");
    EXPECT_EQ(parseError({"--set=", "x"}), "--set: empty value (expected KEY=VALUE)");
}

TEST(CommandLine, RejectsRepeatedSingleUseFlags) {
    EXPECT_EQ(parseError({"--size", "1x1", "--size=2x2"}), "--size: given twice (first '1x1', then '2x2')");
    EXPECT_EQ(parseError({"--frames", "1", "--frames", "1"}), "--frames: given twice (first '1', then '1')");
    EXPECT_EQ(parseError({"--time", "1", "--time", "2"}), "--time: given twice (first '1', then '2')");
    EXPECT_EQ(parseError({"--scene", "a", "--scene", "b"}), "--scene: given twice (first 'a', then 'b')");
    EXPECT_EQ(parseError({"--screenshot", "a.png", "--screenshot", "b.png"}),
              "--screenshot: given twice (first 'a.png', then 'b.png')");
    EXPECT_EQ(parseError({"--device", "a", "--device", "b"}), "--device: given twice (first 'a', then 'b')");
}

TEST(CommandLine, UsageDescribesEveryFlagExitCodesAndExamples) {
    std::string usage = commandLineUsage();
    for (const char* flag : {"--scene", "--headless", "--size", "--frames", "--time", "--screenshot", "--ui",
                             "--validation", "--device", "--set", "--list-scenes", "--list-devices", "--help"}) {
        size_t line = usage.find(std::string("\n  ") + flag);
        ASSERT_NE(line, std::string::npos) << flag;
        size_t end = usage.find('\n', line + 1);
        EXPECT_GT(end - line, std::string(flag).size() + 20) << flag << " has no description";
    }
    EXPECT_NE(usage.find("Exit codes"), std::string::npos);
    EXPECT_NE(usage.find("  " + std::to_string(kExitSuccess) + "  "), std::string::npos);
    EXPECT_NE(usage.find("  " + std::to_string(kExitFailure) + "  "), std::string::npos);
    EXPECT_NE(usage.find("  " + std::to_string(kExitUsage) + "  "), std::string::npos);
    EXPECT_NE(usage.find("Examples"), std::string::npos);
    EXPECT_NE(usage.find("penumbra --headless"), std::string::npos);
}

TEST(CommandLine, UsageExamplesParse) {
    std::string usage = commandLineUsage();
    size_t pos = usage.find("Examples:\n");
    ASSERT_NE(pos, std::string::npos);
    std::string examples = usage.substr(pos);
    size_t count = 0;
    for (size_t at = examples.find("  penumbra"); at != std::string::npos; at = examples.find("  penumbra", at + 1)) {
        size_t end = examples.find('\n', at);
        std::string line = examples.substr(at + 2, end - at - 2);
        std::vector<std::string> words;
        for (size_t i = 0; i < line.size();) {
            size_t space = line.find(' ', i);
            if (space == std::string::npos) space = line.size();
            if (space > i) words.push_back(line.substr(i, space - i));
            i = space + 1;
        }
        std::vector<const char*> argv;
        for (const std::string& word : words) argv.push_back(word.c_str());
        Result<CommandLineOptions> result = parseCommandLine(static_cast<int>(argv.size()), argv.data());
        EXPECT_TRUE(result.ok()) << line << ": " << (result.ok() ? "" : result.error().message);
        ++count;
    }
    EXPECT_GE(count, 3u);
}

} // namespace
} // namespace penumbra
