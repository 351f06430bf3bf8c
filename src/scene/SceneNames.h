// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <string_view>

namespace penumbra {

// The words a scene file uses for enum values, indexed by the enum's value.
inline constexpr std::string_view kSceneFormatName = "penumbra-scene";
inline constexpr std::array<std::string_view, 5> kPrimitiveKindNames{"cube", "sphere", "plane", "quad", "heightmap"};
inline constexpr std::array<std::string_view, 3> kCullNames{"back", "none", "front"};
inline constexpr std::array<std::string_view, 3> kBlendNames{"opaque", "alpha", "mask"};
inline constexpr std::array<std::string_view, 2> kHeightFunctionNames{"flat", "waves"};
inline constexpr std::array<std::string_view, 3> kLightKindNames{"directional", "point", "spot"};

} // namespace penumbra
