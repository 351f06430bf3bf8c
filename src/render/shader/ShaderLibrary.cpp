// SPDX-License-Identifier: MIT
#include "render/shader/ShaderLibrary.h"

#include "render/shader/SpirvValidator.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace penumbra {
namespace {

namespace fs = std::filesystem;
constexpr uint32_t kCacheMagic = 0x31565053; // "SPV1"

uint64_t fnv1a(const std::string& data, uint64_t h = 1469598103934665603ull) {
    for (unsigned char c : data) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

bool readFile(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
}

uint64_t hashFile(const std::string& path) {
    std::string text;
    if (!readFile(path, text)) return 0;
    return fnv1a(text);
}

template <class T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
bool take(const std::string& in, size_t& pos, T& v) {
    if (pos + sizeof(T) > in.size()) return false;
    std::memcpy(&v, in.data() + pos, sizeof(T));
    pos += sizeof(T);
    return true;
}

} // namespace

std::string defaultShaderCacheDir() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/penumbra/spirv";
    if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/penumbra/spirv";
    return (fs::temp_directory_path() / "penumbra-spirv").string();
}

ShaderLibrary::ShaderLibrary(std::string shaderDir, std::string cacheDir, Log& log)
    : mShaderDir(std::move(shaderDir)), mCacheDir(std::move(cacheDir)), mLog(log),
      mCompiler({mShaderDir + "/include"}, &mLog) {}

std::string ShaderLibrary::cachePath(const std::string& name) const {
    const std::string path = mShaderDir + "/" + name;
    char hex[17];
    std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(fnv1a(path)));
    return mCacheDir + "/" + hex + ".spvc";
}

std::vector<fs::file_time_type> ShaderLibrary::mtimesOf(const std::vector<std::string>& files) {
    std::vector<fs::file_time_type> out;
    for (const auto& f : files) {
        std::error_code ec;
        out.push_back(fs::last_write_time(f, ec));
    }
    return out;
}

// Cache record: magic, dependency count, (path, content hash) per dependency, SPIR-V words.
// A record is used only when every dependency still has the recorded content hash and its
// SPIR-V passes the same validation as fresh compiler output (a corrupt record is recompiled).
bool ShaderLibrary::readCache(const std::string& path, Entry& out) const {
    std::string data;
    if (!readFile(path, data)) return false;
    size_t pos = 0;
    uint32_t magic = 0, depCount = 0;
    if (!take(data, pos, magic) || magic != kCacheMagic || !take(data, pos, depCount) || depCount > 256) return false;
    for (uint32_t i = 0; i < depCount; ++i) {
        uint32_t len = 0;
        uint64_t hash = 0;
        if (!take(data, pos, len) || pos + len > data.size()) return false;
        std::string dep = data.substr(pos, len);
        pos += len;
        if (!take(data, pos, hash) || hashFile(dep) != hash) return false;
        out.dependencies.push_back(dep);
    }
    uint32_t words = 0;
    if (!take(data, pos, words) || pos + size_t(words) * 4 != data.size() || words == 0) return false;
    out.spirv.resize(words);
    std::memcpy(out.spirv.data(), data.data() + pos, size_t(words) * 4);
    if (Status valid = validateSpirv(out.spirv, path); !valid) {
        mLog.warn("shader", valid.error().message + "\n(the cached SPIR-V is ignored; recompiling)");
        return false;
    }
    return true;
}

void ShaderLibrary::writeCache(const std::string& path, const Entry& entry) const {
    std::string data;
    put(data, kCacheMagic);
    put(data, static_cast<uint32_t>(entry.dependencies.size()));
    for (const auto& dep : entry.dependencies) {
        put(data, static_cast<uint32_t>(dep.size()));
        data += dep;
        put(data, hashFile(dep));
    }
    put(data, static_cast<uint32_t>(entry.spirv.size()));
    data.append(reinterpret_cast<const char*>(entry.spirv.data()), entry.spirv.size() * 4);
    std::error_code ec;
    fs::create_directories(mCacheDir, ec);
    // A name of its own per writer: test processes running in parallel share one cache folder.
    const std::string tmp = path + ".tmp" + std::to_string(std::random_device{}());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return; // the cache is an optimisation; an unwritable cache folder is not an error
        out.write(data.data(), static_cast<std::streamsize>(data.size()));
        if (!out) return;
    }
    fs::rename(tmp, path, ec);
}

Result<ShaderLibrary::Entry> ShaderLibrary::load(const std::string& name) {
    const std::string path = mShaderDir + "/" + name;
    const std::string cache = cachePath(name);
    Entry entry;
    if (readCache(cache, entry)) {
        mCacheHits++;
    } else {
        entry = Entry{};
        auto compiled = mCompiler.compileFile(path);
        mCompiles++;
        if (!compiled) return compiled.error();
        if (!compiled->infoLog.empty()) mLog.warn("shader", path + ":\n" + compiled->infoLog);
        entry.spirv = std::move(compiled->spirv);
        entry.dependencies = std::move(compiled->dependencies);
        writeCache(cache, entry);
    }
    entry.mtimes = mtimesOf(entry.dependencies);
    return entry;
}

Result<const std::vector<uint32_t>*> ShaderLibrary::get(const std::string& name) {
    if (auto it = mEntries.find(name); it != mEntries.end()) return &it->second.spirv;
    auto entry = load(name);
    if (!entry) {
        mLog.error("shader", entry.error().message);
        return entry.error();
    }
    auto [it, _] = mEntries.emplace(name, std::move(*entry));
    return &it->second.spirv;
}

bool ShaderLibrary::anyChanged() {
    for (const auto& [name, entry] : mEntries)
        if (mtimesOf(entry.dependencies) != entry.mtimes) return true;
    return false;
}

std::vector<std::string> ShaderLibrary::pollChanges() {
    std::vector<std::string> changed;
    for (auto& [name, entry] : mEntries) {
        if (mtimesOf(entry.dependencies) == entry.mtimes) continue;
        auto fresh = load(name);
        if (!fresh) {
            // Keep the last good SPIR-V; remember the new mtimes so the error is logged once.
            entry.mtimes = mtimesOf(entry.dependencies);
            mLog.error("shader", fresh.error().message + "\n(the previous version of " + name +
                                     " and its pipelines stay in use)");
            continue;
        }
        entry = std::move(*fresh);
        mLog.info("shader", "reloaded " + name);
        changed.push_back(name);
    }
    return changed;
}

} // namespace penumbra
