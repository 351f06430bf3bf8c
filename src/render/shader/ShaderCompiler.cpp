// SPDX-License-Identifier: MIT
#include "render/shader/ShaderCompiler.h"

#include "penumbra/core/Log.h"
#include "render/shader/CompilerProcess.h"
#include "render/shader/SpirvValidator.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

bool readText(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
}

EShLanguage toLanguage(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex: return EShLangVertex;
    case ShaderStage::Fragment: return EShLangFragment;
    case ShaderStage::Compute: return EShLangCompute;
    }
    return EShLangVertex;
}

class Includer : public glslang::TShader::Includer {
public:
    Includer(const std::vector<std::string>& dirs, std::vector<std::string>& deps) : mDirs(dirs), mDeps(deps) {}

    IncludeResult* includeLocal(const char* header, const char* includer, size_t depth) override {
        if (depth > 32) return nullptr;
        fs::path base = fs::path(includer ? includer : "").parent_path();
        if (IncludeResult* r = tryOpen(base / header)) return r;
        return includeSystem(header, includer, depth);
    }
    IncludeResult* includeSystem(const char* header, const char*, size_t depth) override {
        if (depth > 32) return nullptr;
        for (const auto& d : mDirs)
            if (IncludeResult* r = tryOpen(fs::path(d) / header)) return r;
        return nullptr;
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    IncludeResult* tryOpen(const fs::path& p) {
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) return nullptr;
        auto* text = new std::string;
        if (!readText(p.string(), *text)) {
            delete text;
            return nullptr;
        }
        const std::string name = fs::weakly_canonical(p, ec).string();
        mDeps.push_back(name);
        return new IncludeResult(name, text->data(), text->size(), text);
    }
    const std::vector<std::string>& mDirs;
    std::vector<std::string>& mDeps;
};

// The child's answer: 'O' + dependencies + SPIR-V + info log, or 'E' + message. Strings and
// arrays are a 32-bit count, then the data.
void putU32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
void putString(std::string& out, const std::string& s) {
    putU32(out, static_cast<uint32_t>(s.size()));
    out += s;
}

std::string encode(const Result<CompiledShader>& result) {
    std::string out;
    if (!result) {
        out += 'E';
        putString(out, result.error().message);
        return out;
    }
    out += 'O';
    putU32(out, static_cast<uint32_t>(result->dependencies.size()));
    for (const auto& dep : result->dependencies) putString(out, dep);
    putU32(out, static_cast<uint32_t>(result->spirv.size()));
    out.append(reinterpret_cast<const char*>(result->spirv.data()), result->spirv.size() * sizeof(uint32_t));
    putString(out, result->infoLog);
    return out;
}

class Reader {
public:
    explicit Reader(const std::string& in) : mIn(in) {}
    bool u32(uint32_t& v) { return bytes(&v, sizeof v); }
    bool string(std::string& s) {
        uint32_t n = 0;
        if (!u32(n) || n > mIn.size() - mPos) return false;
        s.assign(mIn, mPos, n);
        mPos += n;
        return true;
    }
    bool bytes(void* dst, size_t n) {
        if (n > mIn.size() - mPos) return false;
        std::memcpy(dst, mIn.data() + mPos, n);
        mPos += n;
        return true;
    }
    bool atEnd() const { return mPos == mIn.size(); }

private:
    const std::string& mIn;
    size_t mPos = 0;
};

Result<CompiledShader> decode(const std::string& in, const std::string& name) {
    const Error malformed{name + ": the shader compiler process sent a malformed result"};
    Reader r(in);
    char tag = 0;
    if (!r.bytes(&tag, 1)) return malformed;
    if (tag == 'E') {
        std::string message;
        if (!r.string(message) || !r.atEnd()) return malformed;
        return Error{message};
    }
    CompiledShader out;
    uint32_t count = 0;
    if (tag != 'O' || !r.u32(count) || count > 4096) return malformed;
    out.dependencies.resize(count);
    for (auto& dep : out.dependencies)
        if (!r.string(dep)) return malformed;
    if (!r.u32(count) || count > (in.size() / sizeof(uint32_t))) return malformed;
    out.spirv.resize(count);
    if (!r.bytes(out.spirv.data(), size_t(count) * sizeof(uint32_t)) || !r.string(out.infoLog) || !r.atEnd())
        return malformed;
    return out;
}

std::string seconds(std::chrono::milliseconds t) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", static_cast<double>(t.count()) / 1000.0);
    return text;
}

bool testHook(const char* variable) {
    const char* v = std::getenv(variable);
    return v && std::strcmp(v, "1") == 0;
}

// Runs in the forked child before compiling (CompilerProcess.h): lets tests crash or hang it.
void runTestHooks() {
    if (testHook("PENUMBRA_TEST_COMPILER_CRASH")) std::raise(SIGSEGV);
    if (testHook("PENUMBRA_TEST_COMPILER_HANG"))
        for (;;) pause();
}

// Fixed, known-good shaders for ShaderCompiler::warmUp.
const char* warmUpSource(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex: return "#version 460\nvoid main() { gl_Position = vec4(0.0); }\n";
    case ShaderStage::Fragment:
        return "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(0.0); }\n";
    case ShaderStage::Compute: return "#version 460\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
    }
    return "";
}

Result<CompiledShader> validated(Result<CompiledShader> result, const std::string& name) {
    if (!result) return result;
    if (Status valid = validateSpirv(result->spirv, name); !valid) return valid.error();
    return result;
}

} // namespace

Result<ShaderStage> shaderStageFromPath(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".vert") return ShaderStage::Vertex;
    if (ext == ".frag") return ShaderStage::Fragment;
    if (ext == ".comp") return ShaderStage::Compute;
    return Error{path + ": unknown shader stage '" + ext + "' (expected .vert, .frag or .comp)"};
}

// The children fork from a process where this already ran, so they inherit glslang's tables.
ShaderCompiler::ShaderCompiler(std::vector<std::string> includeDirs, Log* log)
    : mIncludeDirs(std::move(includeDirs)), mLog(log) {
    glslang::InitializeProcess();
}

ShaderCompiler::~ShaderCompiler() { glslang::FinalizeProcess(); }

Result<CompiledShader> ShaderCompiler::compileFile(const std::string& path) const {
    auto stage = shaderStageFromPath(path);
    if (!stage) return stage.error();
    std::string source;
    if (!readText(path, source)) return Error{path + ": cannot read the shader file"};
    return compileSource(source, *stage, path);
}

Result<CompiledShader> ShaderCompiler::compileSource(const std::string& source, ShaderStage stage,
                                                     const std::string& name) const {
    warmUp(stage);
    const ChildRun run = runInChildProcess(
        [&] {
            runTestHooks();
            return encode(compileHere(source, stage, name));
        },
        mTimeout);
    switch (run.status) {
    case ChildRun::Status::Finished: return validated(decode(run.output, name), name);
    case ChildRun::Status::Crashed:
        return Error{name + ": the shader compiler crashed (signal " + std::to_string(run.signal) + ", " +
                     signalName(run.signal) + "); glslang 12 crashes on some malformed or unusual input " +
                     "(e.g. '#pragma STDGL'), so look near the last edit"};
    case ChildRun::Status::TimedOut:
        return Error{name + ": the shader compiler timed out after " + seconds(mTimeout) + " and was killed"};
    case ChildRun::Status::Exited:
        return Error{name + ": the shader compiler process exited with code " + std::to_string(run.exitCode) +
                     " without a result"};
    case ChildRun::Status::ReadFailed:
        return Error{name + ": cannot read the shader compiler's result (" + run.detail + ")"};
    case ChildRun::Status::StartFailed: break;
    }
    if (mLog)
        mLog->warn("shader", "cannot start a compiler process (" + run.detail + "); compiling " + name +
                                 " in this process, where a compiler crash would end the program");
    return validated(compileHere(source, stage, name), name);
}

// glslang builds a stage's built-in symbol tables on its first compile and keeps them for the
// process; a child's copy dies with the child. Building them here once per stage, from a fixed
// shader that is known to compile, lets every child inherit them (about 0.2 s less per compile).
void ShaderCompiler::warmUp(ShaderStage stage) const {
    bool& done = mWarm[static_cast<size_t>(stage)];
    if (done) return;
    done = true;
    (void)compileHere(warmUpSource(stage), stage, "warm-up");
}

Result<CompiledShader> ShaderCompiler::compileHere(const std::string& source, ShaderStage stage,
                                                   const std::string& name) const {
    CompiledShader out;
    out.dependencies.push_back(name);
    const EShLanguage lang = toLanguage(stage);
    glslang::TShader shader(lang);
    const char* text = source.c_str();
    const int length = static_cast<int>(source.size());
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &names, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    const auto messages = static_cast<EShMessages>(EShMsgDefault | EShMsgSpvRules | EShMsgVulkanRules);
    Includer includer(mIncludeDirs, out.dependencies);
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer))
        return Error{name + ": compile failed:\n" + shader.getInfoLog()};
    out.infoLog = shader.getInfoLog();
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) return Error{name + ": link failed:\n" + program.getInfoLog()};
    out.infoLog += program.getInfoLog();
    glslang::SpvOptions options;
    options.generateDebugInfo = false;
    options.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(lang), out.spirv, &options);
    if (out.spirv.empty()) return Error{name + ": SPIR-V generation produced nothing"};
    return out;
}

} // namespace penumbra
