// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"
#include "scene/ModelNodes.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/ModelData.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/Material.h"

#include <string>

namespace penumbra {

class RenderContext;

// Loads the glTF model at `path` (loadGltf) and builds it as a scene: one entity per node with
// its name, local transform and parent; one mesh per primitive; a "Camera" framing the model's
// bounds and a "Sun". The loader's warnings go to `log` as warnings. On failure everything
// created so far is released, so `scene` and `render` hold exactly what they held before.
Result<LoadedScene> instantiateModel(const std::string& path, HierarchyContext& scene, RenderContext& render,
                                     Log& log);

} // namespace penumbra
