// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "bench/BenchContext.h"

#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// The scene of a scene-level experiment (`--scene`), loaded with its orbit camera placed.
struct BenchScene {
    LoadedScene loaded;
    std::vector<std::pair<std::string, std::string>> settings; // the scene's own parameter settings
};
Result<BenchScene> loadBenchScene(BenchContext& c);
// The same for a named scene instead of --scene.
Result<BenchScene> loadBenchScene(BenchContext& c, const std::string& scene);
// Applies the scene's settings a case does not set itself, and aims the sun from them.
void applySceneSettings(BenchContext& c, const BenchScene& scene);

} // namespace penumbra
