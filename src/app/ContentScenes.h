// SPDX-License-Identifier: MIT
#pragma once
// Scenes of real-content size for the speed work (`--bench content`): a CAD model from the
// assimp test set and a generated scene the size of the reference shadow-mapping sample's.
#include "app/DemoScenes.h"
#include "penumbra/core/Log.h"

#include <string>

namespace penumbra {

class SceneBuilder;

// Loads a glTF model under a new entity "Model <file>" so that its bounding sphere has radius
// `radius` and its lowest point rests at `where` (x, z centred on it). The model's own camera and
// sun are dropped; its entities and resources go to `out`. Returns the placed bounds.
struct PlacedModel {
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
};
Result<PlacedModel> placeModel(const std::string& path, glm::vec3 where, float radius, HierarchyContext& scene,
                               RenderContext& render, Log& log, LoadedScene& out);

// `engine`: 2CylinderEngine (75,730 triangles in 34 primitives, 121,496 drawn over its 82 nodes)
// on a ground plane, framed to fill most of a 16:9 view.
Status buildEngineScene(SceneBuilder& b, LoadedScene& out, HierarchyContext& scene, RenderContext& render, Log& log);
// `shapes53k`: 53,120 triangles in 12 meshes with normals only (no textures): a terrain patch
// and 11 lumpy spheres of 4,480 triangles, framed as the sample frames its scene.
Status buildShapesScene(SceneBuilder& b, LoadedScene& out);
// `grid65k` (built by name, not listed: `--bench content` uses it): 65,536 cubes, one entity and
// one draw each, on a 256 x 256 grid of 2 m cells, seen from one corner so that most are
// outside the view.
Status buildGridScene(SceneBuilder& b, LoadedScene& out);

} // namespace penumbra
