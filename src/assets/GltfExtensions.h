// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

// Extensions the loader interprets (a material approximation counts as interpreting).
inline constexpr std::string_view kGltfInterpretedExtensions[] = {
    "KHR_materials_emissive_strength",
    "KHR_materials_pbrSpecularGlossiness",
};

// Extensions that only change shading: a file that requires them still loads, with a warning.
inline constexpr std::string_view kGltfShadingOnlyExtensions[] = {
    "KHR_materials_unlit",
    "KHR_technique_webgl",
    "KHR_techniques_webgl",
};

inline bool isGltfInterpretedExtension(std::string_view name) {
    for (std::string_view known : kGltfInterpretedExtensions) {
        if (known == name) return true;
    }
    return false;
}

inline bool isGltfShadingOnlyExtension(std::string_view name) {
    for (std::string_view known : kGltfShadingOnlyExtensions) {
        if (known == name) return true;
    }
    return false;
}

// The first required extension that is neither interpreted nor shading-only, or "".
inline std::string firstUnsupportedRequiredExtension(const std::vector<std::string>& required) {
    for (const std::string& name : required) {
        if (!isGltfInterpretedExtension(name) && !isGltfShadingOnlyExtension(name)) return name;
    }
    return {};
}

} // namespace penumbra
