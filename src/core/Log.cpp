// SPDX-License-Identifier: MIT
#include "penumbra/core/Log.h"

#include <cstdio>

namespace penumbra {

const char* logLevelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
    }
    return "?";
}

void Log::write(LogLevel level, std::string_view source, std::string_view message) {
    std::lock_guard lock(mMutex);
    LogEntry entry{level, std::string(source), std::string(message)};
    mCounts[static_cast<int>(level)]++;
    if (level >= mEchoLevel)
        std::fprintf(stderr, "[%s] %s: %s\n", logLevelName(level), entry.source.c_str(), entry.message.c_str());
    if (mObserver) mObserver(entry);
    if (mEntries.size() < kMaxEntries) {
        mEntries.push_back(std::move(entry));
    } else {
        mEntries[mHead] = std::move(entry);
        mHead = (mHead + 1) % kMaxEntries;
    }
}

std::vector<LogEntry> Log::entries() const {
    std::lock_guard lock(mMutex);
    std::vector<LogEntry> out;
    out.reserve(mEntries.size());
    for (size_t i = 0; i < mEntries.size(); ++i) out.push_back(mEntries[(mHead + i) % mEntries.size()]);
    return out;
}

uint64_t Log::count(LogLevel level) const {
    std::lock_guard lock(mMutex);
    return mCounts[static_cast<int>(level)];
}

void Log::setObserver(std::function<void(const LogEntry&)> observer) {
    std::lock_guard lock(mMutex);
    mObserver = std::move(observer);
}

} // namespace penumbra
