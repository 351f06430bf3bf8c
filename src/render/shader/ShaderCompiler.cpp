// SPDX-License-Identifier: MIT
#include "render/shader/ShaderCompiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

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

} // namespace

Result<ShaderStage> shaderStageFromPath(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".vert") return ShaderStage::Vertex;
    if (ext == ".frag") return ShaderStage::Fragment;
    if (ext == ".comp") return ShaderStage::Compute;
    return Error{path + ": unknown shader stage '" + ext + "' (expected .vert, .frag or .comp)"};
}

ShaderCompiler::ShaderCompiler(std::vector<std::string> includeDirs) : mIncludeDirs(std::move(includeDirs)) {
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
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) return Error{name + ": link failed:\n" + program.getInfoLog()};
    glslang::SpvOptions options;
    options.generateDebugInfo = false;
    options.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(lang), out.spirv, &options);
    if (out.spirv.empty()) return Error{name + ": SPIR-V generation produced nothing"};
    return out;
}

} // namespace penumbra
