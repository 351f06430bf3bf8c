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

#include <csignal>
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

// E5: a save killed at any point leaves the old or the new complete file, and the next save
// removes the killed one's temporary file.
TEST(SceneSave, KilledSavesLeaveTheOldOrTheNewFile) {
    TempDir dir;
    const std::string path = dir.path() + "/scene.json";
    const SceneDescription a = namedScene("a", 300), b = namedScene("b", 300);
    const std::string textA = serializeScene(a), textB = serializeScene(b);
    ASSERT_TRUE(saveSceneFileAtomic(path, a).ok());
    ASSERT_TRUE(saveSceneFileAtomic(path, a).ok()); // now there is a backup to keep
    std::mt19937 random(99);
    for (int round = 0; round < 30; ++round) {
        const pid_t pid = ::fork();
        if (pid == 0) {
            for (int i = 0;; ++i) (void)saveSceneFileAtomic(path, i % 2 ? a : b);
        }
        ASSERT_GT(pid, 0);
        ::usleep(useconds_t(1000 + random() % 20000));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        const std::string now = readText(path);
        ASSERT_TRUE(now == textA || now == textB) << "round " << round << ": " << now.size() << " bytes";
        const std::string backup = readText(path + ".bak");
        ASSERT_TRUE(backup == textA || backup == textB) << "round " << round << ": " << backup.size() << " bytes";
    }
    ASSERT_TRUE(saveSceneFileAtomic(path, a).ok());
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"scene.json", "scene.json.bak"}));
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
