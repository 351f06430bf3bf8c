// SPDX-License-Identifier: MIT
#include "app/ModelInstantiator.h"

#include "assets/GltfLoader.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "scene/ModelNodes.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace penumbra {
namespace {

constexpr float kFramingFovDeg = 55.0f; // CameraSettings' default vertical field of view
constexpr float kFramingFill = 0.7f;    // share of the view height the bounding sphere fills
constexpr float kFramingYawDeg = 35.0f;
constexpr float kFramingPitchDeg = -25.0f;

// As addCameraAndSun(), with the orbit framing the model's bounds; aimSun() and the camera
// controller fill in the transforms.
Status cameraAndSun(const Model& model, const std::string& path, HierarchyContext& scene, LoadedScene& out) {
    const glm::vec3 lo = model.boundsMin, hi = model.boundsMax;
    float radius = 0.5f * glm::length(hi - lo);
    if (!std::isfinite(radius) || radius <= 0.0f) radius = 1.0f;
    // The sphere's silhouette half-angle a obeys sin(a) = radius / distance, and its image
    // half-height tan(a) is kFramingFill of the view's tan(fov / 2).
    const float halfFov = glm::radians(kFramingFovDeg) * 0.5f;
    const float silhouette = std::atan(kFramingFill * std::tan(halfFov));
    out.focus = 0.5f * (lo + hi);
    out.boundsMin = lo;
    out.boundsMax = hi;
    out.distance = radius / std::sin(silhouette);
    out.yawDeg = kFramingYawDeg;
    out.pitchDeg = kFramingPitchDeg;

    out.camera = scene.createEntity("Camera");
    if (!out.camera) return Error{"model '" + path + "': too many entities"};
    out.entities.push_back(out.camera);
    scene.add(out.camera, Transform{});
    // Depth range scaled to the model, far enough for the orbit camera to zoom well out.
    scene.add(out.camera, Camera{.verticalFovRad = glm::radians(kFramingFovDeg),
                                 .nearPlane = std::max(radius * 0.01f, 1e-4f),
                                 .farPlane = std::max((out.distance + radius) * 20.0f, 500.0f)});
    out.sun = scene.createEntity("Sun");
    if (!out.sun) return Error{"model '" + path + "': too many entities"};
    out.entities.push_back(out.sun);
    scene.add(out.sun, Transform{});
    scene.add(out.sun, Light{.type = LightType::Directional});
    return {};
}

} // namespace

Result<LoadedScene> instantiateModel(const std::string& path, HierarchyContext& scene, RenderContext& render,
                                     Log& log) {
    auto model = loadGltf(path);
    if (!model) return model.error();
    for (const std::string& w : model->warnings) log.warn("scene", w);
    auto shared = std::make_shared<const Model>(std::move(*model));
    LoadedScene out;
    if (Status s = instantiateModelNodes(shared, path, Entity{}, scene, render, out); !s) return s.error();
    if (Status s = cameraAndSun(*shared, path, scene, out); !s) {
        releaseScene(out, scene, render);
        return s.error();
    }
    out.name = path;
    return out;
}

} // namespace penumbra
