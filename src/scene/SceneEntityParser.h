// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"
#include "scene/JsonObjectReader.h"

#include <cstddef>
#include <string>

namespace penumbra {

// Limits on what one scene file may ask for (meshes stay below ~4 M vertices each).
inline constexpr size_t kMaxSceneEntities = 65536;
inline constexpr size_t kMaxSceneMaterials = 4096;
inline constexpr uint32_t kMaxSphereSegments = 1024;
inline constexpr uint32_t kMaxSphereRings = 1024;
inline constexpr uint32_t kMaxPlaneSubdivisions = 1024;
inline constexpr uint32_t kMaxHeightmapCells = 2048;
inline constexpr size_t kMaxHeightWaves = 16;
inline constexpr double kMaxPrimitiveSize = 1.0e6;
inline constexpr size_t kMaxModelOverrides = 65536;
inline constexpr double kMaxLightValue = 1.0e6; // colour components, intensity and range
inline constexpr double kMaxConeRadians = 1.5707963267948966;

// Entity `index` of the "entities" array at `pointer`; `materialCount` bounds its material index.
Result<EntityDescription> parseEntity(const Json& value, const std::string& pointer, size_t index,
                                      size_t materialCount, JsonDiagnostics& diag);
Result<PrimitiveDescription> parsePrimitive(const Json& value, const std::string& pointer, JsonDiagnostics& diag);

} // namespace penumbra
