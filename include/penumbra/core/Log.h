// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

enum class LogLevel : uint8_t { Debug, Info, Warning, Error };

const char* logLevelName(LogLevel level);

struct LogEntry {
    LogLevel level;
    std::string source; // "vulkan", "shader", "scene", ...
    std::string message;
};

// The engine's log. Owned by the application and passed by reference (no global logger).
// Thread-safe. Keeps the last kMaxEntries entries for the editor console and echoes to stderr
// at or above the echo level.
class Log {
public:
    static constexpr size_t kMaxEntries = 4096;

    void write(LogLevel level, std::string_view source, std::string_view message);
    void debug(std::string_view source, std::string_view message) { write(LogLevel::Debug, source, message); }
    void info(std::string_view source, std::string_view message) { write(LogLevel::Info, source, message); }
    void warn(std::string_view source, std::string_view message) { write(LogLevel::Warning, source, message); }
    void error(std::string_view source, std::string_view message) { write(LogLevel::Error, source, message); }

    void setEchoLevel(LogLevel level) { mEchoLevel = level; }
    // Copy of the retained entries (the console reads this once per frame).
    std::vector<LogEntry> entries() const;
    uint64_t count(LogLevel level) const;
    // Extra observer called for every entry, under the log's lock; keep it short.
    void setObserver(std::function<void(const LogEntry&)> observer);

private:
    mutable std::mutex mMutex;
    std::vector<LogEntry> mEntries;
    size_t mHead = 0;
    uint64_t mCounts[4] = {};
    LogLevel mEchoLevel = LogLevel::Info;
    std::function<void(const LogEntry&)> mObserver;
};

} // namespace penumbra
