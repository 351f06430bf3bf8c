// SPDX-License-Identifier: MIT
#include "app/CommandLine.h"
#include "app/DemoScenes.h"
#include "penumbra/core/Image.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

extern char** environ;

namespace penumbra {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRunTimeout = std::chrono::seconds(60);

struct RunResult {
    int exitCode = -1; // -1: killed by a signal, timed out or never started
    bool timedOut = false;
    std::string out;
    std::string err;
};

std::ostream& operator<<(std::ostream& os, const RunResult& r) {
    os << "exit " << r.exitCode << (r.timedOut ? " (timed out)" : "") << "\n--- stderr:\n"
       << r.err << "\n--- stdout:\n"
       << r.out;
    return os;
}

std::string envOr(const char* name, const std::string& fallback) {
    const char* value = std::getenv(name);
    return value && *value ? std::string(value) : fallback;
}

std::string outputPath(const std::string& name) {
    const std::string dir = envOr("PENUMBRA_TEST_OUT", "/tmp") + "/cli";
    std::filesystem::create_directories(dir);
    return dir + "/" + name;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Drains both pipes until the child closes them or the deadline passes.
bool drain(int outFd, int errFd, RunResult& result, Clock::time_point deadline) {
    pollfd fds[2] = {{.fd = outFd, .events = POLLIN, .revents = 0}, {.fd = errFd, .events = POLLIN, .revents = 0}};
    std::string* sinks[2] = {&result.out, &result.err};
    int open = 2;
    while (open > 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return false;
        const int ready = poll(fds, 2, int(left));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) return false;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0) continue;
            char buffer[4096];
            const ssize_t n = read(fds[i].fd, buffer, sizeof(buffer));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                fds[i].fd = -1;
                --open;
            } else {
                sinks[i]->append(buffer, size_t(n));
            }
        }
    }
    return true;
}

// Runs $PENUMBRA_BIN without DISPLAY and WAYLAND_DISPLAY, so that it never opens a window.
// With termAfterSeconds > 0 it is sent `stopSignal` after that long.
RunResult runPenumbra(const std::vector<std::string>& args, double termAfterSeconds = 0.0, int stopSignal = SIGTERM) {
    RunResult result;
    const std::string bin = envOr("PENUMBRA_BIN", "");
    if (bin.empty()) {
        ADD_FAILURE() << "PENUMBRA_BIN is not set (ctest sets it to the built penumbra executable)";
        return result;
    }
    std::vector<std::string> argStrings = {bin};
    argStrings.insert(argStrings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argStrings) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "DISPLAY=", 8) != 0 && std::strncmp(*e, "WAYLAND_DISPLAY=", 16) != 0) envp.push_back(*e);
    envp.push_back(nullptr);

    int outPipe[2], errPipe[2];
    if (pipe2(outPipe, O_CLOEXEC) != 0 || pipe2(errPipe, O_CLOEXEC) != 0) {
        ADD_FAILURE() << "pipe: " << std::strerror(errno);
        return result;
    }
    const int devNull = open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t pid = fork();
    if (pid == 0) {
        if (devNull >= 0) dup2(devNull, STDIN_FILENO);
        dup2(outPipe[1], STDOUT_FILENO);
        dup2(errPipe[1], STDERR_FILENO);
        execve(argv[0], argv.data(), envp.data());
        static const char kExecFailed[] = "exec of PENUMBRA_BIN failed\n";
        [[maybe_unused]] ssize_t ignored = write(STDERR_FILENO, kExecFailed, sizeof(kExecFailed) - 1);
        _exit(127);
    }
    close(outPipe[1]);
    close(errPipe[1]);
    if (devNull >= 0) close(devNull);
    if (pid < 0) {
        ADD_FAILURE() << "fork: " << std::strerror(errno);
    } else {
        const auto start = Clock::now();
        bool done = false;
        if (termAfterSeconds > 0.0) {
            done = drain(outPipe[0], errPipe[0], result,
                         start + std::chrono::milliseconds(int64_t(termAfterSeconds * 1000.0)));
            if (!done) kill(pid, stopSignal);
        }
        if (!done && !drain(outPipe[0], errPipe[0], result, start + kRunTimeout)) {
            result.timedOut = true;
            kill(pid, SIGKILL);
        }
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (WIFEXITED(status) && !result.timedOut) result.exitCode = WEXITSTATUS(status);
    }
    close(outPipe[0]);
    close(errPipe[0]);
    return result;
}

struct BadCommandLine {
    const char* name;
    std::vector<std::string> args;
    std::vector<std::string> mentions; // all of these must appear in stderr
};

void PrintTo(const BadCommandLine& c, std::ostream* os) { *os << c.name; }

class CliBadCommandLine : public ::testing::TestWithParam<BadCommandLine> {};

TEST_P(CliBadCommandLine, ExitsWithUsageErrorNamingTheProblem) {
    const BadCommandLine& c = GetParam();
    const RunResult r = runPenumbra(c.args);
    EXPECT_EQ(r.exitCode, kExitUsage) << r;
    for (const std::string& m : c.mentions) EXPECT_NE(r.err.find(m), std::string::npos) << "no '" << m << "' in\n" << r;
    const bool prefixed = r.err.rfind("penumbra: ", 0) == 0 || r.err.find("\npenumbra: ") != std::string::npos;
    EXPECT_TRUE(prefixed) << "no line starting with 'penumbra: ' in\n" << r;
}

// Flags that reach App (--set, --scene, --device) also pass --headless and a short run, so that a
// regression that accepts them stays quick.
INSTANTIATE_TEST_SUITE_P(
    Cli, CliBadCommandLine,
    ::testing::Values(
        BadCommandLine{"UnknownFlag", {"--bogus"}, {"--bogus"}},
        BadCommandLine{"SaveProfileWithoutTheQualityBench", {"--bench", "shadows", "--save-profile"},
                       {"--save-profile", "--bench quality"}},
        BadCommandLine{"UnknownFlagNearAKnownOne", {"--framse", "3"}, {"--framse", "did you mean --frames"}},
        BadCommandLine{"PositionalArgument", {"default"}, {"'default'"}},
        BadCommandLine{"SizeWithoutHeight", {"--size", "12x"}, {"--size", "'12x'"}},
        BadCommandLine{"SizeZeroWidth", {"--size", "0x10"}, {"--size", "0x10", "out of range"}},
        BadCommandLine{"SizeMissingValue", {"--headless", "--size"}, {"--size", "missing value"}},
        BadCommandLine{"FramesZero", {"--frames", "0"}, {"--frames", "out of range"}},
        BadCommandLine{"FramesNotANumber", {"--frames", "abc"}, {"--frames", "'abc'"}},
        BadCommandLine{"FramesTwice", {"--frames", "1", "--frames=2"}, {"--frames", "given twice"}},
        BadCommandLine{"TimeNan", {"--time", "nan"}, {"--time", "'nan'"}},
        BadCommandLine{"ScreenshotNotPng", {"--screenshot", "a.jpg"}, {"--screenshot", "'a.jpg'"}},
        BadCommandLine{"SetWithoutEquals", {"--set", "shadow.resolution"}, {"--set", "'shadow.resolution'", "KEY=VALUE"}},
        BadCommandLine{"SetUnknownKey",
                       {"--headless", "--frames", "1", "--set", "unknown.key=1"},
                       {"--set", "'unknown.key'"}},
        BadCommandLine{"SetMisspelledKey",
                       {"--headless", "--frames", "1", "--set", "shadow.resolutoin=1"},
                       {"'shadow.resolutoin'", "did you mean", "shadow.resolution"}},
        BadCommandLine{"SetOutOfRange",
                       {"--headless", "--frames", "1", "--set", "shadow.resolution=99999"},
                       {"--set", "shadow.resolution", "99999", "out of range"}},
        BadCommandLine{"UnknownScene",
                       {"--headless", "--frames", "1", "--size", "32x32", "--scene", "nosuchscene"},
                       {"--scene", "'nosuchscene'", "default"}},
        BadCommandLine{"UnknownDevice",
                       {"--headless", "--frames", "1", "--size", "32x32", "--device", "nosuchdevice123"},
                       {"--device", "'nosuchdevice123'", "llvmpipe"}}),
    [](const ::testing::TestParamInfo<BadCommandLine>& p) { return std::string(p.param.name); });

TEST(CliBinary, HelpPrintsUsageAndSucceeds) {
    for (const char* flag : {"--help", "-h"}) {
        const RunResult r = runPenumbra({flag});
        EXPECT_EQ(r.exitCode, kExitSuccess) << flag << "\n" << r;
        EXPECT_EQ(r.out, commandLineUsage()) << flag;
        EXPECT_NE(r.out.find("Usage: penumbra"), std::string::npos) << r;
    }
}

TEST(CliBinary, ListScenesNamesEverySceneFileAndBuiltInScene) {
    const RunResult r = runPenumbra({"--list-scenes"});
    EXPECT_EQ(r.exitCode, kExitSuccess) << r;
    EXPECT_NE(r.out.find("default\n"), std::string::npos) << r;
    std::vector<std::string> names;
    for (size_t at = 0, end; (end = r.out.find('\n', at)) != std::string::npos; at = end + 1)
        names.push_back(r.out.substr(at, end - at));
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end())) << "one name a line, in order\n" << r;
    for (const DemoSceneInfo& s : demoScenes())
        EXPECT_NE(r.out.find(std::string(s.name) + "\n"), std::string::npos) << s.name << "\n" << r;
}

TEST(CliBinary, ListDevicesShowsLavapipe) {
    const RunResult r = runPenumbra({"--list-devices"});
    EXPECT_EQ(r.exitCode, kExitSuccess) << r;
    EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r;
}

TEST(CliBinary, HeadlessScreenshotWithValidationSucceeds) {
    const std::string png = outputPath("cli.png");
    std::filesystem::remove(png);
    const RunResult r =
        runPenumbra({"--headless", "--frames", "2", "--size", "96x64", "--screenshot", png, "--validation"});
    ASSERT_EQ(r.exitCode, kExitSuccess) << r;
    EXPECT_NE(r.out.find("2 frames"), std::string::npos) << r;
    auto image = readImage8(png);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, 96u);
    EXPECT_EQ(image->height, 64u);
}

TEST(CliBinary, FixedTimeScreenshotsAreByteIdentical) {
    std::string files[2] = {outputPath("time-a.png"), outputPath("time-b.png")};
    for (const std::string& png : files) {
        std::filesystem::remove(png);
        const RunResult r =
            runPenumbra({"--headless", "--frames", "2", "--size", "96x64", "--time", "1.5", "--screenshot", png});
        ASSERT_EQ(r.exitCode, kExitSuccess) << r;
    }
    const std::string a = readFile(files[0]), b = readFile(files[1]);
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << files[0] << " and " << files[1] << " differ";
}

TEST(CliBinary, UnwritableScreenshotIsARuntimeFailure) {
    const RunResult r = runPenumbra(
        {"--headless", "--frames", "1", "--size", "32x32", "--screenshot", "/proc/penumbra-no-such-dir/shot.png"});
    EXPECT_EQ(r.exitCode, kExitFailure) << r;
    EXPECT_NE(r.err.find("--screenshot"), std::string::npos) << r;
}

TEST(CliBinary, SigtermWritesARecoveryAutosaveThatTheNextStartOffers) {
    const std::string dir = outputPath("recovery");
    std::filesystem::remove_all(dir);
    setenv("PENUMBRA_RECOVERY_DIR", dir.c_str(), 1);
    const RunResult r =
        runPenumbra({"--headless", "--frames", "1000000", "--size", "64x36", "--set", "sun.elevation=23"}, 2.0);
    EXPECT_EQ(r.exitCode, 4) << r; // kExitInterrupted
    EXPECT_NE(r.err.find("autosaved to"), std::string::npos) << r;
    const std::string saved = readFile(dir + "/default.recovery.json");
    EXPECT_NE(saved.find("\"sun.elevation\": 23"), std::string::npos) << saved;
    const RunResult next = runPenumbra({"--headless", "--frames", "1", "--size", "64x36"});
    EXPECT_EQ(next.exitCode, 0) << next;
    EXPECT_NE(next.err.find("recovery autosave"), std::string::npos) << next;
    const RunResult reopen = runPenumbra({"--headless", "--frames", "1", "--size", "64x36", "--scene", dir + "/default.recovery.json"});
    EXPECT_EQ(reopen.exitCode, 0) << reopen;
    unsetenv("PENUMBRA_RECOVERY_DIR");
}

// SIGINT, with the user's scene file in the recovery folder itself: the autosave goes to a file
// of its own and the user's file stays byte for byte as it was.
TEST(CliBinary, SigintWritesARecoveryAutosaveBesideTheUsersFile) {
    const std::string dir = outputPath("recovery-sigint");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string mine = dir + "/mine.json";
    std::string original = readFile(std::string(PENUMBRA_RESOURCE_DIR) + "/scenes/default.json");
    const size_t name = original.find("\"name\": \"default\"");
    ASSERT_NE(name, std::string::npos);
    original.replace(name, 17, "\"name\": \"mine\"");
    std::ofstream(mine, std::ios::binary) << original;
    setenv("PENUMBRA_RECOVERY_DIR", dir.c_str(), 1);
    const RunResult r = runPenumbra(
        {"--headless", "--frames", "1000000", "--size", "64x36", "--scene", mine, "--set", "sun.elevation=31"}, 2.0,
        SIGINT);
    unsetenv("PENUMBRA_RECOVERY_DIR");
    EXPECT_EQ(r.exitCode, 4) << r; // kExitInterrupted
    const std::string says = "interrupted (SIGINT): the scene was autosaved to ";
    const size_t at = r.err.find(says);
    ASSERT_NE(at, std::string::npos) << r;
    const std::string saved = r.err.substr(at + says.size(), r.err.find('\n', at) - at - says.size());
    EXPECT_EQ(saved.rfind(dir + "/", 0), 0u) << saved;
    EXPECT_NE(saved, mine);
    EXPECT_NE(readFile(saved).find("\"sun.elevation\": 31"), std::string::npos) << saved;
    EXPECT_EQ(readFile(mine), original) << "the user's scene file was changed";
}

// Faults injected at the N-th checked Vulkan call (PENUMBRA_INJECT_VK_FAULT) end the process
// cleanly with a distinct code after the recovery autosave; none hangs or aborts.
TEST(CliBinary, DeviceLossAndOutOfMemoryExitCleanlyAfterTheAutosave) {
    const std::string dir = outputPath("fault-recovery");
    setenv("PENUMBRA_RECOVERY_DIR", dir.c_str(), 1);
    struct Case {
        const char* fault;
        int exitCode;
        const char* says;
    };
    for (const Case& c : {Case{"device-lost@2000", 5, "device was lost"}, Case{"oom@2500", 6, "out of memory"},
                          Case{"device-lost@3", 5, "during start-up"}}) {
        std::filesystem::remove_all(dir);
        setenv("PENUMBRA_INJECT_VK_FAULT", c.fault, 1);
        const RunResult r = runPenumbra({"--headless", "--frames", "1000000", "--size", "64x36"});
        unsetenv("PENUMBRA_INJECT_VK_FAULT");
        EXPECT_EQ(r.exitCode, c.exitCode) << c.fault << "\n" << r;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.fault << "\n" << r;
        const bool inLoop = std::string(c.fault).find("@3") == std::string::npos;
        EXPECT_EQ(std::filesystem::exists(dir + "/default.recovery.json"), inLoop) << c.fault;
    }
    unsetenv("PENUMBRA_RECOVERY_DIR");
}

TEST(CliBinary, NoDriverAndAMissingValidationLayerAreClearErrors) {
    const std::string icd = envOr("VK_ICD_FILENAMES", ""), driver = envOr("VK_DRIVER_FILES", "");
    setenv("VK_ICD_FILENAMES", "/nonexistent/icd.json", 1);
    setenv("VK_DRIVER_FILES", "/nonexistent/icd.json", 1);
    const RunResult noDriver = runPenumbra({"--headless", "--frames", "1", "--size", "32x32"});
    setenv("VK_ICD_FILENAMES", icd.c_str(), 1);
    setenv("VK_DRIVER_FILES", driver.c_str(), 1);
    EXPECT_EQ(noDriver.exitCode, 1) << noDriver;
    EXPECT_NE(noDriver.err.find("no Vulkan 1.3 driver found"), std::string::npos) << noDriver;

    const std::string dataDirs = envOr("XDG_DATA_DIRS", "");
    setenv("XDG_DATA_DIRS", "/nonexistent", 1); // where the loader looks for layer manifests
    setenv("VK_LAYER_PATH", "/nonexistent", 1);
    const RunResult noLayer = runPenumbra({"--headless", "--validation", "--frames", "1", "--size", "32x32"});
    if (dataDirs.empty()) unsetenv("XDG_DATA_DIRS");
    else setenv("XDG_DATA_DIRS", dataDirs.c_str(), 1);
    unsetenv("VK_LAYER_PATH");
    EXPECT_EQ(noLayer.exitCode, 2) << noLayer;
    EXPECT_NE(noLayer.err.find("VK_LAYER_KHRONOS_validation is not installed"), std::string::npos) << noLayer;
}

} // namespace
} // namespace penumbra
