// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <string>
#include <vector>

namespace penumbra {

// Recovery autosaves: written when Penumbra is stopped by a signal or a fatal error, never over
// the user's scene file; offered on the next start. One file per scene name in
// $PENUMBRA_RECOVERY_DIR, else $XDG_STATE_HOME/penumbra/recovery, else
// ~/.local/state/penumbra/recovery.
class RecoveryStore {
public:
    explicit RecoveryStore(std::string directory = defaultDirectory()) : mDirectory(std::move(directory)) {}
    static std::string defaultDirectory();

    // Writes (atomically, through saveSceneFileAtomic) the recovery file of `sceneName`; returns its path.
    Result<std::string> write(const std::string& sceneName, const SceneDescription& scene) const;
    // Recovery files present, newest first.
    std::vector<std::string> pending() const;
    // Removes the recovery file of `sceneName` (after the user saved it or opened the recovery).
    void discard(const std::string& sceneName) const;
    std::string pathFor(const std::string& sceneName) const;
    const std::string& directory() const { return mDirectory; }

private:
    std::string mDirectory;
};

} // namespace penumbra
