// SPDX-License-Identifier: MIT
#pragma once
#include <tiny_gltf.h>

#include <cmath>
#include <optional>

namespace penumbra {

// Safe reads of tinygltf::Value trees (extension objects): tinygltf's own Get(key) asserts that
// the value is an object, and GetNumberAsInt() converts out-of-range doubles undefinedly.

inline const tinygltf::Value* gltfMember(const tinygltf::Value& value, const char* key) {
    if (!value.IsObject() || !value.Has(key)) return nullptr;
    return &value.Get(key);
}

inline std::optional<double> gltfNumber(const tinygltf::Value* value) {
    if (value == nullptr || !value->IsNumber()) return std::nullopt;
    const double number = value->GetNumberAsDouble();
    if (!std::isfinite(number)) return std::nullopt;
    return number;
}

inline std::optional<int> gltfInt(const tinygltf::Value* value) {
    std::optional<double> number = gltfNumber(value);
    if (!number || *number != std::floor(*number) || *number < -2147483648.0 || *number > 2147483647.0) {
        return std::nullopt;
    }
    return int(*number);
}

} // namespace penumbra
