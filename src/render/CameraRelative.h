// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/SceneView.h"

namespace penumbra {

// Camera-relative rendering: the view as the GPU draws it, translated so that the camera sits at
// the origin. Draw matrices, lights and bounds lose the camera's position on the CPU (where the
// difference of two nearby large floats is exact) instead of on the GPU after a full matrix
// product, so precision stays where the camera is however far it is from the world's origin.
// The world position of the new origin is world.cameraPosition.
SceneView cameraRelative(const SceneView& world);

// m * translate(offset), computed in double precision: the large translations of the two
// factors cancel without losing the small result.
glm::mat4 translatedBy(const glm::mat4& m, glm::vec3 offset);

} // namespace penumbra
