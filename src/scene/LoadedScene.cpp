// SPDX-License-Identifier: MIT
#include "scene/LoadedScene.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"

namespace penumbra {

void releaseScene(LoadedScene& loaded, HierarchyContext& scene, RenderContext& render) {
    if (loaded.release) loaded.release(scene);
    for (Entity e : loaded.entities) scene.destroyEntity(e);
    for (MaterialHandle m : loaded.materials) render.destroy(m);
    for (TextureHandle t : loaded.textures) render.destroy(t);
    for (MeshHandle m : loaded.meshes) render.destroy(m);
    loaded = LoadedScene{};
}

void addCameraAndSun(HierarchyContext& scene, LoadedScene& out) {
    out.camera = scene.createEntity("Camera");
    scene.add(out.camera, Transform{});
    Camera camera;
    if (out.farPlane > 0.0f) camera.farPlane = out.farPlane;
    scene.add(out.camera, camera);
    out.entities.push_back(out.camera);
    out.sun = scene.createEntity("Sun");
    scene.add(out.sun, Transform{});
    scene.add(out.sun, Light{.type = LightType::Directional});
    out.entities.push_back(out.sun);
}

} // namespace penumbra
