// SPDX-License-Identifier: MIT
#pragma once
#include <string>

namespace penumbra {

// Where the GLSL tree and the resources (scenes) are: the environment variables
// PENUMBRA_SHADER_DIR / PENUMBRA_RESOURCE_DIR when set and not empty (a relocated bundle,
// see docs/bundle.md), else the source-tree folders compiled in. The only readers of the
// compile-time PENUMBRA_SHADER_DIR / PENUMBRA_RESOURCE_DIR macros in the engine.
std::string shaderDir();
std::string resourceDir();

} // namespace penumbra
