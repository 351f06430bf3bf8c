// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

class Log;

enum class ShaderStage : uint8_t { Vertex, Fragment, Compute };

// Stage from the file extension: .vert, .frag, .comp.
Result<ShaderStage> shaderStageFromPath(const std::string& path);

struct CompiledShader {
    std::vector<uint32_t> spirv;
    std::vector<std::string> dependencies; // the source and every file it includes
    std::string infoLog;                   // the compiler's warnings; empty when it had none
};

// GLSL -> SPIR-V (Vulkan 1.3, SPIR-V 1.6) with glslang; the only file that includes glslang.
// `#include "x"` resolves against the including file's folder, then the include folders.
// A failed compile returns the compiler's log (file:line: message).
// glslang 12 crashes or hangs on some malformed inputs, so each compile runs in a forked child
// process (CompilerProcess.h): a crash or a timeout becomes an Error naming the file and the
// signal, and the caller keeps what it had. Only if the child cannot be started does the compile
// run in this process (logged as a warning). The SPIR-V is validated (SpirvValidator.h) before
// it is returned. Not thread-safe: use from the main thread only (see runInChildProcess).
// Test hooks, read in the child: PENUMBRA_TEST_COMPILER_CRASH=1 raises SIGSEGV there,
// PENUMBRA_TEST_COMPILER_HANG=1 makes it sleep until the timeout kills it.
class ShaderCompiler {
public:
    static constexpr std::chrono::milliseconds kDefaultTimeout{20000};

    // `log` (optional, must outlive the compiler) receives the in-process fallback warning.
    explicit ShaderCompiler(std::vector<std::string> includeDirs, Log* log = nullptr);
    ~ShaderCompiler();
    ShaderCompiler(const ShaderCompiler&) = delete;
    ShaderCompiler& operator=(const ShaderCompiler&) = delete;

    Result<CompiledShader> compileFile(const std::string& path) const;
    Result<CompiledShader> compileSource(const std::string& source, ShaderStage stage, const std::string& name) const;
    const std::vector<std::string>& includeDirs() const { return mIncludeDirs; }
    // Longest a compile may take before its process is killed (tests shorten it).
    void setTimeout(std::chrono::milliseconds timeout) { mTimeout = timeout; }

private:
    Result<CompiledShader> compileHere(const std::string& source, ShaderStage stage, const std::string& name) const;
    void warmUp(ShaderStage stage) const;

    std::vector<std::string> mIncludeDirs;
    Log* mLog = nullptr;
    std::chrono::milliseconds mTimeout = kDefaultTimeout;
    mutable std::array<bool, 3> mWarm{}; // per ShaderStage: built-in symbol tables built here
};

} // namespace penumbra
