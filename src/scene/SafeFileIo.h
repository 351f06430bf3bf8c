// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace penumbra {

// The whole content of the regular file at `path` (symbolic links followed), refusing files
// larger than `maxBytes`, directories, devices and FIFOs (which are never opened blocking).
// Errors read "path: what: system reason".
Result<std::string> readRegularFile(const std::string& path, size_t maxBytes);

// Writes all of `data` to `fd`, retrying short writes and EINTR. Errors name `nameForErrors`.
Status writeAllToFd(int fd, std::string_view data, const std::string& nameForErrors);

// Replaces `path` with `contents` so that at every instant `path` is either the old or the new
// complete file, and the new one is on disk when this returns (GLib's CONSISTENT | DURABLE):
// temporary file in the same folder -> write -> fsync -> [old file kept as "<path>.bak"] ->
// rename over `path` -> fsync of the folder. A symbolic link at `path` is followed and kept; the
// file mode of an existing file is kept. Temporary files left by killed saves (their process is
// gone) are removed first. On failure the temporary file is removed and `path` is
// unchanged (unless only the final folder fsync failed, which the error then says).
Status writeFileAtomic(const std::string& path, std::string_view contents, bool keepBackup);

} // namespace penumbra
