// SPDX-License-Identifier: MIT
#include "scene/SafeFileIo.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace penumbra {
namespace {

// Backups are copied (instead of hard-linked) only on filesystems without hard links.
constexpr size_t kMaxBackupCopyBytes = size_t(1) << 30;
constexpr int kTempNameAttempts = 16;

Error systemError(const std::string& path, const std::string& what, int err) {
    return Error{path + ": " + what + ": " + std::system_category().message(err)};
}

std::string byteLimit(size_t bytes) {
    if (bytes >= (size_t(1) << 20) && bytes % (size_t(1) << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

Error tooLarge(const std::string& path, size_t size, size_t maxBytes) {
    return Error{path + ": " + std::to_string(size) + " bytes, more than the " + byteLimit(maxBytes) + " allowed"};
}

struct SplitPath {
    std::string folder;
    std::string name;
};

SplitPath splitPath(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return {".", path};
    return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

// The temporary file of one save: removed on destruction unless committed.
class TempFile {
public:
    TempFile() = default;
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        closeFd();
        if (!mCommitted && !mPath.empty()) ::unlink(mPath.c_str());
    }

    // O_EXCL with a fresh name per attempt: never opens someone else's file. Mode 0666 minus
    // the umask, like any newly created file.
    Status create(const SplitPath& target, const std::string& nameForErrors) {
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        for (int attempt = 0; attempt < kTempNameAttempts; ++attempt) {
            char suffix[64];
            std::snprintf(suffix, sizeof suffix, ".tmp-%ld-%llx", long(::getpid()),
                          static_cast<unsigned long long>(stamp) + static_cast<unsigned long long>(attempt));
            std::string candidate = target.folder + "/." + target.name + suffix;
            mFd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (mFd >= 0) {
                mPath = std::move(candidate);
                return {};
            }
            if (errno != EEXIST) break;
        }
        const int error = errno;
        return systemError(nameForErrors, "cannot create a temporary file in '" + target.folder + "'", error);
    }
    int fd() const { return mFd; }
    const std::string& path() const { return mPath; }
    // close() reports deferred write errors (NFS, quotas), so its result matters.
    int closeFd() {
        if (mFd < 0) return 0;
        const int r = ::close(mFd);
        mFd = -1;
        return r;
    }
    void commit() { mCommitted = true; }

private:
    int mFd = -1;
    std::string mPath;
    bool mCommitted = false;
};

// Returns 0 or the errno of a failed folder fsync. Filesystems that cannot fsync a folder
// (EINVAL) have nothing more to flush.
int syncFolder(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return errno;
    const int r = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    return r == 0 || err == EINVAL ? 0 : err;
}

// Temporary files of saves that were killed before their rename: named by a process that is gone.
void removeStaleTempFiles(const SplitPath& target) {
    DIR* dir = ::opendir(target.folder.c_str());
    if (!dir) return;
    const std::string prefix = "." + target.name + ".tmp-";
    while (const dirent* entry = ::readdir(dir)) {
        const std::string_view name(entry->d_name);
        if (name.substr(0, prefix.size()) != prefix) continue;
        const long pid = std::strtol(entry->d_name + prefix.size(), nullptr, 10);
        if (pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
            ::unlinkat(::dirfd(dir), entry->d_name, 0);
    }
    ::closedir(dir);
}

// Makes "<target>.bak" the current content of target while target stays in place: a hard link
// to the same inode (which the later rename leaves holding the old version), made under a
// temporary name and renamed over the old backup so that some backup exists at every instant.
Status keepBackup(const std::string& target, const std::string& tempPath, const std::string& nameForErrors) {
    const std::string backup = target + ".bak";
    const std::string staging = tempPath + ".bak";
    if (::link(target.c_str(), staging.c_str()) == 0) {
        const int r = ::rename(staging.c_str(), backup.c_str());
        const int err = errno;
        // rename() does nothing when both names already link to one file; drop the extra name.
        ::unlink(staging.c_str());
        if (r == 0) return {};
        return systemError(nameForErrors, "cannot keep the previous version as '" + backup + "'", err);
    }
    const int err = errno;
    if (err != EPERM && err != EOPNOTSUPP && err != EMLINK && err != ENOSYS)
        return systemError(nameForErrors, "cannot keep the previous version as '" + backup + "'", err);
    auto old = readRegularFile(target, kMaxBackupCopyBytes);
    if (!old) return Error{nameForErrors + ": cannot keep the previous version: " + old.error().message};
    return writeFileAtomic(backup, *old, false);
}

} // namespace

Result<std::string> readRegularFile(const std::string& path, size_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        const int error = errno;
        return systemError(path, "cannot open", error);
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int error = errno;
        return systemError(path, "cannot inspect", error);
    }
    if (S_ISDIR(st.st_mode)) return Error{path + ": is a folder, not a file"};
    if (!S_ISREG(st.st_mode)) return Error{path + ": not a regular file"};
    if (uint64_t(st.st_size) > maxBytes) return tooLarge(path, size_t(st.st_size), maxBytes);
    std::string data;
    data.reserve(size_t(st.st_size));
    char chunk[65536];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            return systemError(path, "cannot read", error);
        }
        if (n == 0) break;
        if (data.size() + size_t(n) > maxBytes) return tooLarge(path, data.size() + size_t(n), maxBytes);
        data.append(chunk, size_t(n));
    }
    return data;
}

Status writeAllToFd(int fd, std::string_view data, const std::string& nameForErrors) {
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            return systemError(nameForErrors, "cannot write", error);
        }
        if (n == 0) return Error{nameForErrors + ": cannot write: no progress"};
        data.remove_prefix(size_t(n));
    }
    return {};
}

Status writeFileAtomic(const std::string& path, std::string_view contents, bool keepBackupCopy) {
    std::string target = path;
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
        char* real = ::realpath(path.c_str(), nullptr);
        if (!real) {
            const int error = errno;
            return systemError(path, "cannot follow the symbolic link", error);
        }
        target = real;
        std::free(real);
    }
    bool exists = false;
    if (::stat(target.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode)) return Error{path + ": not a regular file; refusing to replace it"};
        exists = true;
    } else if (const int error = errno; error != ENOENT) {
        return systemError(path, "cannot inspect", error);
    }
    const SplitPath split = splitPath(target);
    if (split.name.empty()) return Error{path + ": not a file name"};

    removeStaleTempFiles(split);
    TempFile temp;
    if (Status s = temp.create(split, path); !s) return s;
    if (exists) (void)::fchmod(temp.fd(), st.st_mode & 07777); // best effort, as editors do
    if (Status s = writeAllToFd(temp.fd(), contents, path + " (temporary file '" + temp.path() + "')"); !s) return s;
    if (::fsync(temp.fd()) != 0) {
        const int error = errno;
        return systemError(path, "cannot flush '" + temp.path() + "' to disk", error);
    }
    if (temp.closeFd() != 0) {
        const int error = errno;
        return systemError(path, "cannot finish writing '" + temp.path() + "'", error);
    }
    if (exists && keepBackupCopy) {
        if (Status s = keepBackup(target, temp.path(), path); !s) return s;
    }
    if (::rename(temp.path().c_str(), target.c_str()) != 0) {
        const int error = errno;
        return systemError(path, "cannot move '" + temp.path() + "' into place", error);
    }
    temp.commit();
    if (const int err = syncFolder(split.folder); err != 0)
        return systemError(path, "saved, but flushing the folder '" + split.folder + "' to disk failed", err);
    return {};
}

} // namespace penumbra
