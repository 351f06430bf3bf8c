// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/core/Log.h"

#include <cstdint>
#include <vector>

namespace penumbra {

// The "Console" window: the log's retained entries at or above a level, filtered by a substring
// of the source or message, following the newest entry while scrolled to the bottom.
class EditorConsole {
public:
    explicit EditorConsole(Log& log) : mLog(log) {}
    void draw(const EditorRect& rect);

private:
    void refresh();

    Log& mLog;
    int mLevel = 0;
    char mFilter[128] = {};
    // Log::entries() copies the whole log: it is re-read only when the entry count moved.
    std::vector<LogEntry> mEntries;
    uint64_t mSeen = UINT64_MAX;
    std::vector<uint32_t> mShown; // indices into mEntries that pass level and filter
    int mShownLevel = -1;
    std::string mShownFilter;
    bool mShownStale = true;
};

} // namespace penumbra
