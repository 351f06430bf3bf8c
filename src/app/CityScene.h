// SPDX-License-Identifier: MIT
#pragma once
#include "app/DemoScenes.h"

#include <vector>

namespace penumbra {

class SceneBuilder;

// One box of the city: a unit cube scaled and placed, with one of kCityMaterials materials
// (0 asphalt ground, 1 concrete, 2 brick, 3 glass, 4 metal).
struct CityBox {
    glm::vec3 position{0.0f};
    glm::vec3 scale{1.0f};
    int material = 0;
    bool ground = false; // the ground plane (a plane mesh of `scale` x, z), not a cube
};
inline constexpr int kCityMaterials = 5;
// The city's boxes, ground first; the same for every call.
std::vector<CityBox> cityLayout();
// Its materials' albedos and PBR terms (metallic, roughness), by CityBox::material.
glm::vec3 cityAlbedo(int material);
glm::vec2 cityPbr(int material);

// `city`: 1,600 blocks 8..90 m tall on a 2.4 km square (one cube mesh, three facade materials)
// and a street of 2.5 m posts and benches in front of a camera at street level, with a 3 km far
// plane and shadow.cascadeLambda 0.9. One 2048² shadow map over the whole city has texels 1.5 m
// wide: the posts' shadows vanish and the blocks' are ragged; cascades resolve both
// (docs/accuracy.md).
Status buildCityScene(SceneBuilder& b, LoadedScene& out);

} // namespace penumbra
