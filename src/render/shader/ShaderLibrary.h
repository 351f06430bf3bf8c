// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"
#include "render/shader/ShaderCompiler.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace penumbra {

// Shaders by name ("scene.frag") from the shader folder. SPIR-V is cached on disk by the content
// hash of the source and every file it includes, outside the source tree. pollChanges() notices
// edited files and recompiles; a failed compile keeps the last good SPIR-V and logs the error.
class ShaderLibrary {
public:
    ShaderLibrary(std::string shaderDir, std::string cacheDir, Log& log);

    // SPIR-V of the named shader (compiled or from the cache); the pointer stays valid until the
    // next successful reload of that shader.
    Result<const std::vector<uint32_t>*> get(const std::string& name);
    // Names whose sources changed and that recompiled successfully since the last poll.
    std::vector<std::string> pollChanges();
    // Whether pollChanges() would find an edited file (no compiling).
    bool anyChanged();

    uint64_t cacheHits() const { return mCacheHits; }
    uint64_t compiles() const { return mCompiles; }
    const std::string& shaderDir() const { return mShaderDir; }

private:
    struct Entry {
        std::vector<uint32_t> spirv;
        std::vector<std::string> dependencies;
        std::vector<std::filesystem::file_time_type> mtimes;
        bool failedLastTime = false;
    };
    Result<Entry> load(const std::string& name);
    bool readCache(const std::string& path, Entry& out) const;
    void writeCache(const std::string& path, const Entry& entry) const;
    std::string cachePath(const std::string& name) const;
    static std::vector<std::filesystem::file_time_type> mtimesOf(const std::vector<std::string>& files);

    std::string mShaderDir;
    std::string mCacheDir;
    Log& mLog;
    ShaderCompiler mCompiler;
    std::map<std::string, Entry> mEntries;
    uint64_t mCacheHits = 0;
    uint64_t mCompiles = 0;
};

// Where compiled SPIR-V is cached: $XDG_CACHE_HOME/penumbra/spirv, else ~/.cache/penumbra/spirv.
std::string defaultShaderCacheDir();

} // namespace penumbra
