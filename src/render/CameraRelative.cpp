// SPDX-License-Identifier: MIT
#include "render/CameraRelative.h"

namespace penumbra {
namespace {

glm::vec3 minus(glm::vec3 p, glm::vec3 origin) { return glm::vec3(glm::dvec3(p) - glm::dvec3(origin)); }

} // namespace

glm::mat4 translatedBy(const glm::mat4& m, glm::vec3 offset) {
    glm::dmat4 t(1.0);
    t[3] = glm::dvec4(glm::dvec3(offset), 1.0);
    return glm::mat4(glm::dmat4(m) * t);
}

SceneView cameraRelative(const SceneView& world) {
    const glm::vec3 origin = world.cameraPosition;
    SceneView v = world;
    v.view = translatedBy(world.view, origin);
    v.cameraPosition = glm::vec3(0.0f);
    for (DrawItem& d : v.draws) d.world[3] = glm::vec4(minus(glm::vec3(d.world[3]), origin), d.world[3].w);
    for (LocalLight& l : v.lights) l.position = minus(l.position, origin);
    v.boundsMin = minus(world.boundsMin, origin);
    v.boundsMax = minus(world.boundsMax, origin);
    return v;
}

} // namespace penumbra
