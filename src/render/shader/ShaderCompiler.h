// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

enum class ShaderStage : uint8_t { Vertex, Fragment, Compute };

// Stage from the file extension: .vert, .frag, .comp.
Result<ShaderStage> shaderStageFromPath(const std::string& path);

struct CompiledShader {
    std::vector<uint32_t> spirv;
    std::vector<std::string> dependencies; // the source and every file it includes
};

// GLSL -> SPIR-V (Vulkan 1.3, SPIR-V 1.6) with glslang; the only file that includes glslang.
// `#include "x"` resolves against the including file's folder, then the include folders.
// A failed compile returns the compiler's log (file:line: message).
class ShaderCompiler {
public:
    explicit ShaderCompiler(std::vector<std::string> includeDirs);
    ~ShaderCompiler();
    ShaderCompiler(const ShaderCompiler&) = delete;
    ShaderCompiler& operator=(const ShaderCompiler&) = delete;

    Result<CompiledShader> compileFile(const std::string& path) const;
    Result<CompiledShader> compileSource(const std::string& source, ShaderStage stage, const std::string& name) const;
    const std::vector<std::string>& includeDirs() const { return mIncludeDirs; }

private:
    std::vector<std::string> mIncludeDirs;
};

} // namespace penumbra
