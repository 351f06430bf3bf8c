// SPDX-License-Identifier: MIT
#pragma once
#include "scene/LoadedScene.h"
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <string>
#include <vector>

namespace penumbra {

class RenderContext;

// Creates what `description` says in `scene` and `render`: one mesh per distinct primitive,
// the materials (albedo textures read as sRGB, relative paths resolved against `baseDir`), the
// entities (Name, Transform, Render when they have a primitive, parents), then the "Camera" and
// "Sun" entities as buildDemoScene() makes them. Entities are listed in file order, Camera and
// Sun last. Entities with a model but no primitive are created without a Render component and
// a warning is logged (glTF models are loaded elsewhere). Entities with a primitive but no
// material share one default material. Entities also get the scene components of
// scene/SceneComponents.h (ScenePrimitive, SceneMaterial unless on the default material,
// SceneModel, SceneRotationDegrees) so that describeScene() can write them back.
// The textures are appended to `textures`: LoadedScene has no list for them, so the caller
// destroys them after releaseScene(). On failure everything created so far is released, `scene`,
// `render` and `textures` are as before and the error names the scene and the JSON pointer.
Result<LoadedScene> instantiateScene(const SceneDescription& description, const std::string& baseDir,
                                     HierarchyContext& scene, RenderContext& render, Log& log,
                                     std::vector<TextureHandle>& textures);

} // namespace penumbra
