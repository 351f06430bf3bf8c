// SPDX-License-Identifier: MIT
#include "penumbra/core/Log.h"
#include "render/shader/ShaderCompiler.h"
#include "render/shader/ShaderLibrary.h"
#include "render/shader/SpirvValidator.h"
#include "support/HeadlessFixture.h"
#include "support/ScopedEnv.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include <sys/wait.h>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("penumbra-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::trunc) << text;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// True when this process has no child left, running or unreaped.
bool noChildProcesses() { return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const std::string kGoodFrag = "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1); }\n";
// `#pragma STDGL` makes glslang 12.0.0 read past a one-element token vector (handlePragma;
// RELIABILITY.md B3, glslang PR #4342). Whether that faults depends on the heap the compiler
// process inherits: it does in a fresh process, not always after other tests ran here.
const std::string kCrashingFrag =
    "#version 460\n#pragma STDGL\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1); }\n";

std::string withPragmaStdgl(const std::string& source) {
    const size_t afterVersion = source.find('\n') + 1;
    return source.substr(0, afterVersion) + "#pragma STDGL\n" + source.substr(afterVersion);
}

// First in the file (and so in the binary): the fault needs a heap close to a fresh process's.
TEST(ShaderCompilerProcess, ARealGlslangCrashIsAnErrorNamingTheFileAndSignal) {
    ShaderCompiler compiler({std::string(PENUMBRA_SHADER_DIR) + "/include"});
    const std::string post = readFile(fs::path(PENUMBRA_SHADER_DIR) / "post.frag");
    int crashes = 0;
    for (const std::string& source : {kCrashingFrag, withPragmaStdgl(post)}) {
        auto r = compiler.compileSource(source, ShaderStage::Fragment, "pragma.frag");
        EXPECT_TRUE(noChildProcesses()) << "the compiler process must be reaped";
        if (r.ok()) continue; // the out-of-bounds read hit harmless memory this time
        const std::string& m = r.error().message;
        EXPECT_TRUE(contains(m, "pragma.frag: the shader compiler crashed (signal ")) << m;
        EXPECT_TRUE(contains(m, "SIGSEGV") || contains(m, "SIGABRT") || contains(m, "SIGBUS")) << m;
        crashes++;
    }
    // The parent's glslang state is untouched: the next compile works.
    EXPECT_TRUE(compiler.compileSource(kGoodFrag, ShaderStage::Fragment, "good.frag").ok());
    if (crashes == 0) GTEST_SKIP() << "#pragma STDGL did not fault in this process state (run this test alone)";
}

TEST(ShaderCompiler, EveryShaderInTheTreeCompiles) {
    ShaderCompiler compiler({std::string(PENUMBRA_SHADER_DIR) + "/include"});
    int count = 0;
    for (const auto& e : fs::directory_iterator(PENUMBRA_SHADER_DIR)) {
        if (!e.is_regular_file()) continue;
        auto r = compiler.compileFile(e.path().string());
        EXPECT_TRUE(r.ok()) << e.path() << ": " << (r.ok() ? "" : r.error().message);
        if (r.ok()) {
            EXPECT_EQ(r->spirv.at(0), 0x07230203u);
        }
        count++;
    }
    EXPECT_GE(count, 6);
}

TEST(ShaderCompiler, ErrorsNameTheFileAndLine) {
    ShaderCompiler compiler({});
    auto r = compiler.compileSource("#version 460\nvoid main() {\n  undeclared = 1.0;\n}\n", ShaderStage::Fragment,
                                    "broken.frag");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("broken.frag"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(":3"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("undeclared"), std::string::npos) << r.error().message;
}

TEST(ShaderCompiler, UnknownStageAndMissingFileAreErrors) {
    ShaderCompiler compiler({});
    EXPECT_FALSE(compiler.compileFile("/nonexistent/shader.vert").ok());
    EXPECT_FALSE(shaderStageFromPath("x.glsl").ok());
}

TEST(ShaderLibrary, CachesByContentAndRecompilesWhenAnIncludeChanges) {
    const fs::path dir = freshDir("shaders"), cache = freshDir("cache");
    fs::create_directories(dir / "include");
    writeFile(dir / "include" / "value.glsl", "const float kValue = 0.5;\n");
    writeFile(dir / "a.frag", "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"value.glsl\"\n"
                              "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(kValue); }\n");
    Log log;
    log.setEchoLevel(LogLevel::Error);
    {
        ShaderLibrary lib(dir.string(), cache.string(), log);
        ASSERT_TRUE(lib.get("a.frag").ok());
        EXPECT_EQ(lib.compiles(), 1u);
    }
    {
        ShaderLibrary lib(dir.string(), cache.string(), log);
        ASSERT_TRUE(lib.get("a.frag").ok());
        EXPECT_EQ(lib.cacheHits(), 1u) << "a second start must load SPIR-V from the cache";
        EXPECT_EQ(lib.compiles(), 0u);
    }
    writeFile(dir / "include" / "value.glsl", "const float kValue = 0.25;\n");
    ShaderLibrary lib(dir.string(), cache.string(), log);
    ASSERT_TRUE(lib.get("a.frag").ok());
    EXPECT_EQ(lib.compiles(), 1u) << "an edited include invalidates the cached SPIR-V";
}

TEST(ShaderLibrary, HotReloadKeepsTheLastGoodVersionOnFailure) {
    const fs::path dir = freshDir("reload"), cache = freshDir("reload-cache");
    const std::string good = "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1); }\n";
    writeFile(dir / "b.frag", good);
    Log log;
    log.setEchoLevel(LogLevel::Error);
    ShaderLibrary lib(dir.string(), cache.string(), log);
    auto first = lib.get("b.frag");
    ASSERT_TRUE(first.ok());
    const std::vector<uint32_t> before = **first;

    // File times have coarse resolution on some file systems; make sure the edit is seen.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    writeFile(dir / "b.frag", "#version 460\nvoid main() { this is not glsl }\n");
    fs::last_write_time(dir / "b.frag", fs::file_time_type::clock::now() + std::chrono::seconds(1));
    const uint64_t errorsBefore = log.count(LogLevel::Error);
    EXPECT_TRUE(lib.pollChanges().empty());
    EXPECT_GT(log.count(LogLevel::Error), errorsBefore) << "the compiler's message must reach the log";
    EXPECT_EQ(**lib.get("b.frag"), before) << "a failed reload keeps the previous SPIR-V";

    writeFile(dir / "b.frag", "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(0.5); }\n");
    fs::last_write_time(dir / "b.frag", fs::file_time_type::clock::now() + std::chrono::seconds(2));
    const auto changed = lib.pollChanges();
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0], "b.frag");
    EXPECT_NE(**lib.get("b.frag"), before);
}

TEST(ShaderCompilerProcess, ASimulatedCrashReportsSignalNumberAndName) {
    ShaderCompiler compiler({});
    {
        ScopedEnv crash("PENUMBRA_TEST_COMPILER_CRASH", "1");
        auto r = compiler.compileSource(kGoodFrag, ShaderStage::Fragment, "hooked.frag");
        ASSERT_FALSE(r.ok());
        EXPECT_TRUE(contains(r.error().message, "hooked.frag: the shader compiler crashed (signal 11, SIGSEGV)"))
            << r.error().message;
    }
    EXPECT_TRUE(noChildProcesses());
    EXPECT_TRUE(compiler.compileSource(kGoodFrag, ShaderStage::Fragment, "good.frag").ok());
}

TEST(ShaderCompilerProcess, AHangingCompilerIsKilledAtTheTimeout) {
    ShaderCompiler compiler({});
    compiler.setTimeout(std::chrono::milliseconds(300));
    ScopedEnv hang("PENUMBRA_TEST_COMPILER_HANG", "1");
    const auto start = std::chrono::steady_clock::now();
    auto r = compiler.compileSource(kGoodFrag, ShaderStage::Fragment, "slow.frag");
    const auto elapsed = std::chrono::steady_clock::now() - start;
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error().message, "slow.frag: the shader compiler timed out after 0.3 s"))
        << r.error().message;
    EXPECT_LT(elapsed, std::chrono::seconds(5));
    EXPECT_TRUE(noChildProcesses()) << "the killed child must be reaped";
}

TEST(ShaderCompilerProcess, ResultsCrossThePipeIntact) {
    const fs::path dir = freshDir("pipe");
    fs::create_directories(dir / "include");
    writeFile(dir / "include" / "v.glsl", "const float kV = 0.5;\n");
    writeFile(dir / "w.frag", "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"v.glsl\"\n"
                              "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(kV); }\n");
    ShaderCompiler compiler({(dir / "include").string()});
    auto r = compiler.compileFile((dir / "w.frag").string());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->dependencies.size(), 2u);
    EXPECT_TRUE(contains(r->dependencies[1], "v.glsl")) << r->dependencies[1];
    EXPECT_TRUE(validateSpirv(r->spirv, "w.frag").ok());
    // Compiler errors come back as text, with file and line.
    auto bad = compiler.compileSource("#version 460\nvoid main() { x; }\n", ShaderStage::Fragment, "bad.frag");
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(contains(bad.error().message, "bad.frag:2")) << bad.error().message;
}

TEST(ShaderCompilerValidation, GarbageWordsAreRejected) {
    ShaderCompiler compiler({});
    auto good = compiler.compileSource(kGoodFrag, ShaderStage::Fragment, "good.frag");
    ASSERT_TRUE(good.ok()) << good.error().message;
    EXPECT_TRUE(validateSpirv(good->spirv, "good.frag").ok());

    auto message = [](const std::vector<uint32_t>& words) {
        Status s = validateSpirv(words, "x.spv");
        return s.ok() ? std::string("(accepted)") : s.error().message;
    };
    EXPECT_TRUE(contains(message({}), "x.spv: invalid SPIR-V: 0 words")) << message({});
    EXPECT_TRUE(contains(message({0xDEADBEEFu, 0x10600u, 0, 10, 0}), "bad magic number 0xdeadbeef"));
    EXPECT_TRUE(contains(message({0x03022307u, 0x10600u, 0, 10, 0}), "byte-swapped"));
    EXPECT_TRUE(contains(message({0x07230203u, 0x20000u, 0, 10, 0}), "unsupported version word 0x00020000"));
    EXPECT_TRUE(contains(message({0x07230203u, 0x10600u, 0, 0, 0}), "id bound is 0"));

    std::vector<uint32_t> body = good->spirv; // a valid header over garbage instructions
    for (size_t i = 5; i < body.size(); ++i) body[i] = 0xA5A5A5A5u ^ uint32_t(i * 2654435761u);
    const std::string m = message(body);
    EXPECT_TRUE(contains(m, "x.spv: invalid SPIR-V: ")) << m;
    EXPECT_FALSE(contains(m, "(accepted)"));

    std::vector<uint32_t> truncated(good->spirv.begin(), good->spirv.begin() + good->spirv.size() / 2);
    EXPECT_FALSE(validateSpirv(truncated, "half.spv").ok());
}

TEST(ShaderCompilerCache, ACorruptCacheRecordIsRecompiled) {
    const fs::path dir = freshDir("corrupt"), cache = freshDir("corrupt-cache");
    writeFile(dir / "c.frag", kGoodFrag);
    Log log;
    log.setEchoLevel(LogLevel::Error);
    std::vector<uint32_t> original;
    {
        ShaderLibrary lib(dir.string(), cache.string(), log);
        auto s = lib.get("c.frag");
        ASSERT_TRUE(s.ok());
        original = **s;
    }
    fs::path record;
    for (const auto& e : fs::directory_iterator(cache))
        if (e.path().extension() == ".spvc") record = e.path();
    ASSERT_FALSE(record.empty());
    // Keep the record's framing and the SPIR-V header; scramble the instructions after it.
    std::string data = readFile(record);
    const std::string magic("\x03\x02\x23\x07", 4);
    const size_t spirv = data.rfind(magic);
    ASSERT_NE(spirv, std::string::npos);
    for (size_t i = spirv + 20; i < data.size(); ++i) data[i] = static_cast<char>(0xA5 ^ (i * 31));
    std::ofstream(record, std::ios::binary | std::ios::trunc) << data;

    ShaderLibrary lib(dir.string(), cache.string(), log);
    const uint64_t warnings = log.count(LogLevel::Warning);
    auto s = lib.get("c.frag");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(lib.cacheHits(), 0u) << "a record whose SPIR-V fails validation must not be used";
    EXPECT_EQ(lib.compiles(), 1u);
    EXPECT_EQ(**s, original);
    EXPECT_GT(log.count(LogLevel::Warning), warnings) << "the corrupt record is reported";
    ShaderLibrary again(dir.string(), cache.string(), log);
    ASSERT_TRUE(again.get("c.frag").ok());
    EXPECT_EQ(again.cacheHits(), 1u) << "the rewritten record is good again";
}

TEST(ShaderCompilerHotReload, ACompilerCrashKeepsTheLastGoodVersion) {
    const fs::path dir = freshDir("crash-reload"), cache = freshDir("crash-reload-cache");
    writeFile(dir / "d.frag", kGoodFrag);
    Log log;
    log.setEchoLevel(LogLevel::Error);
    ShaderLibrary lib(dir.string(), cache.string(), log);
    auto first = lib.get("d.frag");
    ASSERT_TRUE(first.ok());
    const std::vector<uint32_t> before = **first;

    writeFile(dir / "d.frag", kCrashingFrag);
    fs::last_write_time(dir / "d.frag", fs::file_time_type::clock::now() + std::chrono::seconds(1));
    {
        ScopedEnv crash("PENUMBRA_TEST_COMPILER_CRASH", "1"); // the pragma alone may not fault (see above)
        EXPECT_TRUE(lib.pollChanges().empty());
    }
    const auto entries = log.entries();
    ASSERT_FALSE(entries.empty());
    const std::string& m = entries.back().message;
    EXPECT_TRUE(contains(m, "d.frag: the shader compiler crashed (signal ")) << m;
    EXPECT_TRUE(contains(m, "the previous version of d.frag and its pipelines stay in use")) << m;
    EXPECT_EQ(**lib.get("d.frag"), before);
}

// The whole path on lavapipe: a copy of the shader tree, a post.frag edit that crashes the
// compiler, RenderContext::reloadChangedShaders(); the frame after it is the frame before it.
class ShaderCompilerPipelineReload : public HeadlessRenderTest {};

TEST_F(ShaderCompilerPipelineReload, ACompilerCrashKeepsTheRunningPipeline) {
    const fs::path dir = freshDir("pipeline-shaders") / "shaders";
    fs::copy(PENUMBRA_SHADER_DIR, dir, fs::copy_options::recursive);
    const fs::path cacheDir = freshDir("pipeline-cache");
    ScopedEnv shaders("PENUMBRA_SHADER_DIR", dir.c_str());
    RenderConfig config{.width = 64, .height = 64, .validation = true, .shaderCacheDir = cacheDir.string()};
    auto render = RenderContext::create(config, mLog);
    ASSERT_TRUE(render.ok()) << render.error().message;
    mRender = std::move(*render);
    mWidth = mHeight = 64;
    Entity camera = addCamera({0, 1, 4}, {0, 1, 0});
    addSun({0.3f, 1.0f, 0.2f}, glm::vec3(1.0f), 2.0f);
    renderOnce(camera, RenderSettings{}, {.display = true});
    const Image8 before = mRender->capturedDisplay();

    const std::string post = readFile(dir / "post.frag");
    writeFile(dir / "post.frag", withPragmaStdgl(post));
    fs::last_write_time(dir / "post.frag", fs::file_time_type::clock::now() + std::chrono::seconds(1));
    const uint64_t errors = mLog.count(LogLevel::Error);
    {
        ScopedEnv crash("PENUMBRA_TEST_COMPILER_CRASH", "1"); // the pragma alone may not fault (see above)
        mRender->reloadChangedShaders();
    }
    EXPECT_EQ(mLog.count(LogLevel::Error), errors + 1);
    const std::string m = mLog.entries().back().message;
    EXPECT_TRUE(contains(m, "post.frag: the shader compiler crashed (signal ")) << m;
    renderOnce(camera, RenderSettings{}, {.display = true});
    EXPECT_EQ(mRender->capturedDisplay().rgba, before.rgba) << "the previous post pipeline must stay in use";

    // A good edit afterwards goes through PipelineCache::reload as usual.
    writeFile(dir / "post.frag", post + "\n// edited\n");
    fs::last_write_time(dir / "post.frag", fs::file_time_type::clock::now() + std::chrono::seconds(2));
    mRender->reloadChangedShaders();
    EXPECT_TRUE(contains(mLog.entries().back().message, "rebuilt pipeline")) << mLog.entries().back().message;
    renderOnce(camera, RenderSettings{}, {.display = true});
    EXPECT_EQ(mRender->capturedDisplay().rgba, before.rgba);
}

} // namespace
} // namespace penumbra
