// SPDX-License-Identifier: MIT
#include "core/Paths.h"

#include <cstdlib>

namespace penumbra {
namespace {

std::string fromEnvironment(const char* variable, const char* fallback) {
    const char* value = std::getenv(variable);
    return value && *value ? std::string(value) : std::string(fallback);
}

} // namespace

std::string shaderDir() { return fromEnvironment("PENUMBRA_SHADER_DIR", PENUMBRA_SHADER_DIR); }
std::string resourceDir() { return fromEnvironment("PENUMBRA_RESOURCE_DIR", PENUMBRA_RESOURCE_DIR); }

} // namespace penumbra
