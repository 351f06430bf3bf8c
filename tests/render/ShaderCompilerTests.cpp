// SPDX-License-Identifier: MIT
#include "penumbra/core/Log.h"
#include "render/shader/ShaderCompiler.h"
#include "render/shader/ShaderLibrary.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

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

} // namespace
} // namespace penumbra
