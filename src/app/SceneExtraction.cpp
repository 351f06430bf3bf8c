// SPDX-License-Identifier: MIT
#include "app/SceneExtraction.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace penumbra {

glm::mat4 vulkanPerspective(float verticalFovRad, float aspect, float nearPlane, float farPlane) {
    glm::mat4 p = glm::perspective(verticalFovRad, aspect, nearPlane, farPlane);
    p[1][1] *= -1.0f;
    return p;
}

SceneView extractSceneView(HierarchyContext& scene, Entity camera, float aspect, const RenderContext& render,
                           double time) {
    SceneView view;
    view.time = time;
    if (const Transform* t = scene.get<Transform>(camera)) {
        view.view = glm::inverse(t->world);
        view.cameraPosition = glm::vec3(t->world[3]);
    }
    Camera cam;
    if (const Camera* c = scene.get<Camera>(camera)) cam = *c;
    view.proj = vulkanPerspective(cam.verticalFovRad, aspect, cam.nearPlane, cam.farPlane);
    view.nearPlane = cam.nearPlane;
    view.farPlane = cam.farPlane;

    bool haveSun = false;
    scene.each<Light, Transform>([&](Entity, Light& light, Transform& t) {
        if (light.type != LightType::Directional) {
            LocalLight l;
            l.position = glm::vec3(t.world[3]);
            l.range = light.range;
            l.radiance = light.color * light.intensity;
            l.spot = light.type == LightType::Spot;
            const glm::vec3 axis = -glm::vec3(t.world[2]); // spots shine along world -Z
            const float len = glm::length(axis);
            l.direction = len > 0.0f ? axis / len : glm::vec3(0.0f, -1.0f, 0.0f);
            l.cosInner = std::cos(light.innerConeRad);
            l.cosOuter = std::cos(light.outerConeRad);
            view.lights.push_back(l);
            return;
        }
        if (haveSun) return;
        haveSun = true;
        view.sunDirection = glm::normalize(glm::vec3(t.world[2])); // +Z axis points toward the sun
        view.sunColor = light.color;
        view.sunIntensity = light.intensity * sunAboveHorizon(view.sunDirection.y);
        view.sunLightIntensity = light.intensity;
    });
    if (!haveSun) view.sunIntensity = view.sunLightIntensity = 0.0f;

    glm::vec3 lo(1e30f), hi(-1e30f);
    scene.each<Render, Transform>([&](Entity, Render& r, Transform& t) {
        view.draws.push_back({r.mesh, r.material, t.world, r.castShadows});
        glm::vec3 bmin, bmax;
        if (!render.meshBounds(r.mesh, bmin, bmax)) return;
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 c{(i & 1) ? bmax.x : bmin.x, (i & 2) ? bmax.y : bmin.y, (i & 4) ? bmax.z : bmin.z};
            const glm::vec3 w = glm::vec3(t.world * glm::vec4(c, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    });
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    view.boundsMin = lo;
    view.boundsMax = hi;
    return view;
}

} // namespace penumbra
