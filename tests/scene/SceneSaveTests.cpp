// SPDX-License-Identifier: MIT
// saveSceneFileAtomic(): backups, permissions, links and what failures leave behind.
#include "scene/SafeFileIo.h"
#include "scene/SceneFile.h"
#include "scene/SceneTestSupport.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>

namespace penumbra {
namespace {

constexpr int kSkipExit = 77;

SceneDescription namedScene(const std::string& name, size_t entities = 1) {
    SceneDescription d;
    d.name = name;
    for (size_t i = 0; i < entities; ++i) {
        EntityDescription e{.name = name + " entity " + std::to_string(i)};
        e.primitive = PrimitiveDescription{.kind = PrimitiveKind::Cube};
        // What format version 3 added: lights, cameras, models with node overrides.
        if (i % 4 == 1) e.light = LightDescription{.type = LightKind::Spot, .intensity = float(i)};
        if (i % 4 == 2) e.camera = CameraComponentDescription{.verticalFovRadians = 0.5f};
        if (i % 4 == 3) {
            e.model = "models/" + name + ".gltf";
            e.overrides = {ModelNodeOverride{.node = uint32_t(i), .nodeName = "node", .transform = true,
                                             .position = {float(i), 0, 0}, .visible = false}};
        }
        d.entities.push_back(e);
    }
    return d;
}

struct ChildOutcome {
    int exitCode = -1;
    std::string message; // the failed Status's message
};

// Runs `save` in a forked child so that privilege drops and resource limits stay there. With
// `unprivileged`, a root child first becomes nobody (65534); exit code kSkipExit if it cannot.
ChildOutcome runInChild(const std::function<Status()>& save, bool unprivileged,
                        const std::function<void()>& setup = {}) {
    int fds[2];
    if (::pipe(fds) != 0) return {};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        if (unprivileged && ::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(kSkipExit);
        if (setup) setup();
        const Status s = save();
        const std::string message = s.ok() ? "" : s.error().message;
        const bool sent = ::write(fds[1], message.data(), message.size()) == ssize_t(message.size());
        ::_exit(s.ok() ? 0 : (sent ? 1 : 2));
    }
    ::close(fds[1]);
    ChildOutcome out;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) out.message.append(buffer, size_t(n));
    ::close(fds[0]);
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) out.exitCode = WEXITSTATUS(status);
    return out;
}

TEST(SceneSave, KeepsThePreviousVersionAsBak) {
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("a")).ok());
    EXPECT_EQ(readText(path), serializeScene(namedScene("a")));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});

    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("b")).ok());
    EXPECT_EQ(readText(path), serializeScene(namedScene("b")));
    EXPECT_EQ(readText(path + ".bak"), serializeScene(namedScene("a")));

    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("c")).ok());
    EXPECT_EQ(readText(path + ".bak"), serializeScene(namedScene("b")));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"scene.json", "scene.json.bak"})) << "temporary files left";
    auto loaded = loadSceneFile(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->name, "c");
}

TEST(SceneSave, OverwritesDamagedFilesAndKeepsThemAsBak) {
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    writeText(path, "{ not json");
    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("fixed")).ok());
    EXPECT_EQ(readText(path + ".bak"), "{ not json");
}

TEST(SceneSave, KeepsTheFileModeAndFollowsSymbolicLinks) {
    TempDir dir;
    const std::string real = dir.path() + "/real.json";
    const std::string link = dir.path() + "/link.json";
    ASSERT_TRUE(saveSceneFileAtomic(real, namedScene("old")).ok());
    ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
    ASSERT_EQ(::symlink("real.json", link.c_str()), 0);
    ASSERT_TRUE(saveSceneFileAtomic(link, namedScene("new")).ok());
    struct stat st {};
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced by a file";
    ASSERT_EQ(::stat(real.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(readText(real), serializeScene(namedScene("new")));
    EXPECT_EQ(readText(real + ".bak"), serializeScene(namedScene("old")));
}

uint32_t killSeed() {
    const char* v = std::getenv("PENUMBRA_KILL_SEED");
    return v && *v ? uint32_t(std::strtoul(v, nullptr, 10)) : 20240611u;
}

// E5: 1000 saves killed at random moments leave the old or the new complete file (and backup),
// and the next save removes the killed ones' temporary files. Each round forks a child that
// saves once (its first save is slower: copy-on-write faults), says it is ready, then saves a and
// b in turn; it is SIGKILLed after a random delay of up to two saves' duration from then.
// PENUMBRA_KILL_SEED=N replays the same delays.
TEST(SceneSave, KilledSavesLeaveTheOldOrTheNewFile) {
    using Clock = std::chrono::steady_clock;
    constexpr int kKills = 1000;
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    // Files of several pages, small enough for 1000 rounds in a minute under ASan too.
    const SceneDescription a = namedScene("a", 64), b = namedScene("b", 64);
    const std::string textA = serializeScene(a), textB = serializeScene(b);
    ASSERT_TRUE(saveSceneFileAtomic(path, a).ok());
    const auto measureStart = Clock::now();
    constexpr int kTimedSaves = 10;
    for (int i = 0; i < kTimedSaves; ++i) ASSERT_TRUE(saveSceneFileAtomic(path, i % 2 ? b : a).ok());
    const auto saveMicros = std::max<int64_t>(
        1, std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - measureStart).count() / kTimedSaves);
    ASSERT_EQ(readText(path), textB);

    const uint32_t seed = killSeed();
    std::printf("[kill] seed %u (PENUMBRA_KILL_SEED), %zu-byte files, one save takes %lld us, %d kills after 0..%lld "
                "us\n",
                seed, textA.size(), (long long)saveMicros, kKills, (long long)(2 * saveMicros));
    std::mt19937 random(seed);
    std::uniform_int_distribution<int64_t> delay(0, 2 * saveMicros);
    int leftTempFile = 0, sawA = 0, sawB = 0;
    for (int round = 0; round < kKills; ++round) {
        int ready[2];
        ASSERT_EQ(::pipe(ready), 0);
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::close(ready[0]);
            (void)saveSceneFileAtomic(path, round % 2 ? a : b);
            const char go = 1;
            if (::write(ready[1], &go, 1) != 1) ::_exit(2);
            for (int i = round + 1;; ++i) (void)saveSceneFileAtomic(path, i % 2 ? a : b);
        }
        ::close(ready[1]);
        ASSERT_GT(pid, 0);
        char go = 0;
        const bool started = ::read(ready[0], &go, 1) == 1;
        ::close(ready[0]);
        const auto delayUs = delay(random);
        if (started && delayUs > 0) ::usleep(useconds_t(delayUs));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(started) << "round " << round << ": the saving child did not start";
        const std::string now = readText(path);
        ASSERT_TRUE(now == textA || now == textB)
            << "round " << round << " (" << delayUs << " us): " << now.size() << " bytes";
        (now == textA ? sawA : sawB)++;
        const std::string backup = readText(path + ".bak");
        ASSERT_TRUE(backup == textA || backup == textB)
            << "round " << round << " (" << delayUs << " us): backup " << backup.size() << " bytes";
        const std::string killedTemp = ".scene.json.tmp-" + std::to_string(pid) + "-";
        for (const std::string& name : dir.entries()) {
            if (name.rfind(killedTemp, 0) == 0) {
                ++leftTempFile;
                break;
            }
        }
    }
    ASSERT_TRUE(saveSceneFileAtomic(path, a).ok());
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"scene.json", "scene.json.bak"}));
    std::printf("[kill] %d kills: %d left a temporary file (killed inside a save), the file held a %d times, b %d "
                "times\n", kKills, leftTempFile, sawA, sawB);
    // The delays must reach into the saves, or the test shows nothing.
    EXPECT_GT(leftTempFile, 0);
    EXPECT_GT(sawA, 0);
    EXPECT_GT(sawB, 0);
}

TEST(SceneSave, ReadOnlyFolderFailsAndLeavesTheOriginal) {
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("original")).ok());
    const std::string original = readText(path);
    ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
    const ChildOutcome r = runInChild([&] { return saveSceneFileAtomic(path, namedScene("replacement")); }, true);
    ::chmod(dir.path().c_str(), 0755);
    if (r.exitCode == kSkipExit) GTEST_SKIP() << "cannot drop root privileges here";
    EXPECT_EQ(r.exitCode, 1) << r.message;
    EXPECT_EQ(r.message, path + ": cannot create a temporary file in '" + dir.path() + "': Permission denied");
    EXPECT_EQ(readText(path), original);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});
}

TEST(SceneSave, MissingFolderFails) {
    TempDir dir;
    const std::string path = dir.path() + "/gone/scene.json";
    Status s = saveSceneFileAtomic(path, namedScene("x"));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message,
              path + ": cannot create a temporary file in '" + dir.path() + "/gone': No such file or directory");
}

// A full disk seen through RLIMIT_FSIZE: the temporary file's write fails with EFBIG.
TEST(SceneSave, WriteFailureLeavesTheOriginalAndNoTemporaryFile) {
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    ASSERT_TRUE(saveSceneFileAtomic(path, namedScene("original")).ok());
    const std::string original = readText(path);
    const SceneDescription big = namedScene("big", 200);
    ASSERT_GT(serializeScene(big).size(), 4096u);
    const ChildOutcome r = runInChild([&] { return saveSceneFileAtomic(path, big); }, false, [] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, RLIM_INFINITY};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    });
    EXPECT_EQ(r.exitCode, 1) << r.message;
    EXPECT_EQ(r.message.rfind(path + " (temporary file '" + dir.path() + "/.scene.json.tmp-", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("'): cannot write: File too large"), std::string::npos) << r.message;
    EXPECT_EQ(readText(path), original);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});
}

TEST(SceneSave, DevFullReportsNoSpace) {
    const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
    if (fd < 0) GTEST_SKIP() << "/dev/full is not available";
    const Status s = writeAllToFd(fd, "some scene text", "/dev/full");
    ::close(fd);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, "/dev/full: cannot write: No space left on device");
    const Status save = saveSceneFileAtomic("/dev/full", namedScene("x"));
    ASSERT_FALSE(save.ok());
    EXPECT_EQ(save.error().message, "/dev/full: not a regular file (not overwriting it: its version cannot be checked)");
}

TEST(SceneSave, RefusesToReplaceAFolder) {
    TempDir dir;
    ASSERT_EQ(::mkdir((dir.path() + "/sub").c_str(), 0755), 0);
    const Status s = writeFileAtomic(dir.path() + "/sub", "x", true);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, dir.path() + "/sub: not a regular file; refusing to replace it");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
}

} // namespace
} // namespace penumbra
