// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/render/AtmosphereParams.h"
#include "penumbra/render/RenderSettings.h"

#include "interop.h"

#include <glm/glm.hpp>

namespace penumbra {

// The atmosphere's uniforms for a camera at world position `camera` (world y = 0 is the ground;
// a camera below it is held just above) and a sun of radiance scale `sunRadiance` (colour times
// intensity before the horizon fade) and angular diameter.
gpu::AtmosphereUniforms makeAtmosphereUniforms(const AtmosphereSettings& a, glm::vec3 camera, glm::vec3 sunRadiance,
                                               float sunAngularDiameterDeg);

// Transmittance of the atmosphere from the camera toward the sun (unit vector `toSun`): what
// reaches the ground of the sun's light. 0 where the planet blocks the sun's centre. A CPU ray
// march of its own (64 steps), not the LUT.
glm::vec3 sunTransmittance(const gpu::AtmosphereUniforms& u, glm::vec3 toSun);

// The same atmosphere in the reference integrator's units (metres, per metre).
AtmosphereParams atmosphereParams(const AtmosphereSettings& a);

// Whether aerial perspective changes what this scene shows: on, off, or (auto) the scene's
// bounds reach farther than 1 km from the camera.
bool aerialPerspectiveNeeded(const AtmosphereSettings& a, glm::vec3 camera, glm::vec3 boundsMin, glm::vec3 boundsMax);

} // namespace penumbra
