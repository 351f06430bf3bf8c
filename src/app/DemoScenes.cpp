// SPDX-License-Identifier: MIT
#include "app/DemoScenes.h"

#include "app/CityScene.h"
#include "app/ContentScenes.h"
#include "app/LightField.h"
#include "app/SceneBuilder.h"
#include "app/ModelInstantiator.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "penumbra/render/RenderContext.h"
#include "scene/PrimitiveMesh.h"
#include "scene/SceneComponents.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace penumbra {
namespace {

Status buildDefault(SceneBuilder& b, LoadedScene& out) {
    PENUMBRA_TRY(plane, b.mesh(makePlane(24.0f, 24.0f, 1), "ground"));
    PENUMBRA_TRY(cube, b.mesh(makeCube(1.0f), "cube"));
    PENUMBRA_TRY(sphere, b.mesh(makeUvSphere(1.0f, 48, 24), "sphere"));
    PENUMBRA_TRY(ground, b.material("ground", {0.4f, 0.4f, 0.36f}, 0.1f, 16.0f, PbrTerms{0.0f, 0.85f}));
    PENUMBRA_TRY(red, b.material("red", {0.75f, 0.18f, 0.12f}, 0.4f, 32.0f, PbrTerms{0.0f, 0.5f}));
    PENUMBRA_TRY(blue, b.material("blue", {0.15f, 0.3f, 0.8f}, 0.8f, 96.0f, PbrTerms{0.0f, 0.3f}));
    PENUMBRA_TRY(ivory, b.material("ivory", {0.85f, 0.8f, 0.7f}, 0.3f, 24.0f, PbrTerms{0.0f, 0.55f}));
    PENUMBRA_TRY(gold, b.material("gold", {0.85f, 0.62f, 0.2f}, 0.9f, 128.0f, PbrTerms{1.0f, 0.3f}));
    b.object("Ground", *plane, *ground, {0, 0, 0});
    b.object("Crate", *cube, *red, {-3.0f, 1.0f, 0.5f}, glm::vec3(2.0f));
    b.object("Crate lid", *cube, *ivory, {-3.0f, 2.5f, 0.5f}, glm::vec3(1.0f),
             glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0)));
    b.object("Sphere", *sphere, *blue, {1.0f, 1.0f, 1.5f});
    b.object("Pillar", *cube, *ivory, {3.5f, 2.0f, -3.0f}, glm::vec3(0.8f, 4.0f, 0.8f));
    b.object("Small sphere", *sphere, *gold, {-0.5f, 0.5f, -3.0f}, glm::vec3(0.5f));
    b.object("Slab", *cube, *ivory, {4.0f, 0.25f, 3.0f}, glm::vec3(3.0f, 0.5f, 1.5f),
             glm::angleAxis(glm::radians(-20.0f), glm::vec3(0, 1, 0)));
    out.focus = {0.0f, 1.0f, 0.0f};
    out.distance = 15.0f;
    out.yawDeg = 35.0f;
    out.pitchDeg = -28.0f;
    return {};
}

Status buildTerrain(SceneBuilder& b, LoadedScene& out) {
    auto height = [](float u, float v) {
        return 1.2f * std::sin(u * 9.0f) * std::cos(v * 7.0f) + 0.6f * std::sin((u + v) * 17.0f);
    };
    PENUMBRA_TRY(grid, b.mesh(makeHeightmapGrid(128, 128, 40.0f, 40.0f, height), "terrain"));
    PENUMBRA_TRY(sphere, b.mesh(makeUvSphere(1.0f, 32, 16), "sphere"));
    PENUMBRA_TRY(grass, b.material("grass", {0.3f, 0.5f, 0.22f}, 0.05f, 8.0f, PbrTerms{0.0f, 0.9f}));
    PENUMBRA_TRY(white, b.material("white", {0.9f, 0.9f, 0.9f}, 0.6f, 64.0f, PbrTerms{0.0f, 0.4f}));
    b.object("Terrain", *grid, *grass, {0, 0, 0});
    for (int i = 0; i < 5; ++i) b.object("Ball " + std::to_string(i), *sphere, *white, {-8.0f + 4.0f * i, 3.5f, 0.0f});
    out.focus = {0.0f, 1.0f, 0.0f};
    out.distance = 26.0f;
    out.yawDeg = 20.0f;
    out.pitchDeg = -30.0f;
    return {};
}

Status buildWater(SceneBuilder& b, LoadedScene& out, RenderContext& render, const WaterSettings* water) {
    // The grid is displaced in water.vert; 2 subdivisions a metre resolve the shortest default wave.
    PENUMBRA_TRY(grid, b.mesh(makePlane(60.0f, 60.0f, 160), "water"));
    PENUMBRA_TRY(cube, b.mesh(makeCube(1.0f), "cube"));
    PENUMBRA_TRY(sphere, b.mesh(makeUvSphere(1.0f, 32, 16), "sphere"));
    MaterialDesc surface;
    surface.name = "water";
    surface.vertexShader = "water.vert";
    surface.fragmentShader = "water.frag";
    surface.cull = CullMode::None;
    surface.vertexLayout = VertexLayout::PositionOnly;
    auto waterMaterial = render.createMaterial(surface);
    if (!waterMaterial) return waterMaterial.error();
    out.materials.push_back(*waterMaterial);
    PENUMBRA_TRY(stone, b.material("stone", {0.45f, 0.42f, 0.38f}, 0.1f, 16.0f));
    PENUMBRA_TRY(buoy, b.material("buoy", {0.8f, 0.25f, 0.1f}, 0.5f, 48.0f));
    Entity sea = b.object("Sea", *grid, *waterMaterial, {0, 0, 0});
    b.scene().get<Render>(sea)->castShadows = false; // the shadow pass does not displace the grid
    b.object("Pier post", *cube, *stone, {-4.0f, 1.0f, -2.0f}, glm::vec3(0.8f, 5.0f, 0.8f));
    b.object("Pier post 2", *cube, *stone, {-1.0f, 1.0f, -5.0f}, glm::vec3(0.8f, 5.0f, 0.8f));
    PENUMBRA_TRY(crate, b.material("crate", {0.55f, 0.38f, 0.2f}, 0.2f, 16.0f));
    const std::pair<glm::vec3, float> floats[] = {{{3.0f, 0.0f, 1.0f}, 0.35f}, {{-2.0f, 0.0f, 4.0f}, 0.25f},
                                                 {{6.0f, 0.0f, -4.0f}, 0.3f}};
    for (int i = 0; i < 3; ++i) {
        const auto [rest, sink] = floats[i];
        Entity e = i == 0 ? b.object("Buoy", *sphere, *buoy, rest, glm::vec3(0.7f))
                          : b.object("Crate " + std::to_string(i), *cube, *crate, rest, glm::vec3(0.9f));
        if (!water) continue;
        // Floating: ride the same Gerstner surface the vertex shader draws, sunk by `sink`.
        b.scene().add(e, Tick{[water, rest, sink](Entity, Transform& t, double time, double) {
            const glm::vec3 p = gerstnerPosition(*water, {rest.x, rest.z}, float(time));
            const glm::vec3 n = gerstnerNormal(*water, {rest.x, rest.z}, float(time));
            t.position = p - glm::vec3(0.0f, sink, 0.0f);
            t.rotation = glm::rotation(glm::vec3(0, 1, 0), n);
        }});
    }
    out.focus = {0.0f, 0.5f, 0.0f};
    out.distance = 22.0f;
    out.yawDeg = 10.0f;
    out.pitchDeg = -10.0f;
    // Sunset: a low, warm sun ahead of the camera, a darker sky and exposure up a little.
    out.settings = {{"sun.elevation", "5"}, {"sun.azimuth", "195"}, {"sun.color", "1,0.5,0.25"},
                    {"sun.intensity", "2.2"}, {"sun.ambient", "0.18"}, {"sun.ambientColor", "0.6,0.45,0.45"},
                    {"post.exposure", "0.3"}};
    return {};
}

// An orrery: planets on rotating pivots, a moon on a planet's pivot; every motion is a per-tick
// callback on a parent transform, children follow through the hierarchy.
Status buildOrrery(SceneBuilder& b, LoadedScene& out) {
    PENUMBRA_TRY(sphere, b.mesh(makeUvSphere(1.0f, 32, 16), "sphere"));
    PENUMBRA_TRY(disc, b.mesh(makeUvSphere(1.0f, 48, 8), "disc"));
    PENUMBRA_TRY(plane, b.mesh(makePlane(30.0f, 30.0f, 2), "table"));
    PENUMBRA_TRY(table, b.material("table", {0.18f, 0.12f, 0.08f}, 0.1f, 16.0f));
    PENUMBRA_TRY(brass, b.material("brass", {0.8f, 0.6f, 0.25f}, 0.9f, 96.0f, PbrTerms{1.0f, 0.35f}));
    PENUMBRA_TRY(sunMat, b.material("sun", {1.0f, 0.75f, 0.3f}, 0.0f, 8.0f));
    PENUMBRA_TRY(blue, b.material("planet", {0.2f, 0.4f, 0.85f}, 0.5f, 48.0f));
    PENUMBRA_TRY(red, b.material("mars", {0.75f, 0.3f, 0.15f}, 0.3f, 24.0f));
    PENUMBRA_TRY(grey, b.material("moon", {0.6f, 0.6f, 0.6f}, 0.2f, 16.0f));
    HierarchyContext& s = b.scene();
    b.object("Table", *plane, *table, {0, 0, 0});
    b.object("Base", *disc, *brass, {0, 0.1f, 0}, glm::vec3(1.5f, 0.1f, 1.5f));
    Entity core = b.object("Sun", *sphere, *sunMat, {0, 2.0f, 0}, glm::vec3(0.8f));
    auto pivot = [&](const std::string& name, Entity parent, float radiansPerSecond) {
        Entity e = s.createEntity(name);
        s.add(e, Transform{});
        s.add(e, Tick{[radiansPerSecond](Entity, Transform& t, double time, double) {
            t.rotation = glm::angleAxis(float(time) * radiansPerSecond, glm::vec3(0, 1, 0));
        }});
        s.setParent(e, parent);
        out.entities.push_back(e);
        return e;
    };
    // Pivots hang under the sun but must not inherit its scale: scale the sun's mesh child instead.
    s.get<Transform>(core)->scale = glm::vec3(1.0f);
    Entity earthOrbit = pivot("Earth orbit", core, 0.5f);
    Entity earth = b.object("Earth", *sphere, *blue, {4.0f, 0, 0}, glm::vec3(0.45f));
    s.setParent(earth, earthOrbit);
    Entity moonOrbit = pivot("Moon orbit", earth, 2.0f);
    Entity moon = b.object("Moon", *sphere, *grey, {2.2f, 0, 0}, glm::vec3(0.35f));
    s.setParent(moon, moonOrbit);
    Entity marsOrbit = pivot("Mars orbit", core, 0.3f);
    Entity mars = b.object("Mars", *sphere, *red, {6.5f, 0, 0}, glm::vec3(0.35f));
    s.setParent(mars, marsOrbit);
    out.focus = {0.0f, 1.5f, 0.0f};
    out.distance = 16.0f;
    out.yawDeg = 25.0f;
    out.pitchDeg = -30.0f;
    out.settings = {{"sun.elevation", "55"}, {"sun.azimuth", "140"}};
    return {};
}

// glTF models from the assimp test set side by side on a ground plane, each scaled to ~3 m.
Status buildModels(SceneBuilder& b, LoadedScene& out, HierarchyContext& scene, RenderContext& render, Log& log) {
    const std::string dir = "/usr/share/assimp/models/glTF2/";
    const std::pair<const char*, glm::vec3> models[] = {
        {"BoxTextured-glTF-Binary/BoxTextured.glb", {-5.0f, 0.0f, 0.0f}},
        {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", {0.0f, 0.0f, 0.0f}},
        {"ClearCoat-glTF/ClearCoatTest.gltf", {5.0f, 0.0f, 0.0f}},
    };
    // The ground as a scene file would describe it, so the CPU references can rebuild it.
    const PrimitiveDescription groundShape{.kind = PrimitiveKind::Plane, .sizeX = 30.0f, .sizeZ = 16.0f, .subdivisions = 2};
    const MaterialDescription groundLook{.name = "ground", .baseColor = {0.35f, 0.35f, 0.33f},
                                         .roughness = roughnessFromShininess(16.0f), .specular = 0.1f, .shininess = 16.0f};
    PENUMBRA_TRY(plane, b.mesh(buildPrimitiveMesh(groundShape), "ground"));
    PENUMBRA_TRY(ground, b.material(groundLook.name, groundLook.baseColor, groundLook.specular, groundLook.shininess));
    const Entity groundEntity = b.object("Ground", *plane, *ground, {0, 0, 0});
    scene.add(groundEntity, ScenePrimitive{groundShape});
    scene.add(groundEntity, SceneMaterial{groundLook, TextureHandle{}});
    for (const auto& [file, where] : models)
        if (auto placed = placeModel(dir + file, where, 1.5f, scene, render, log, out); !placed) return placed.error();
    out.focus = {0.0f, 1.5f, 0.0f};
    out.distance = 16.0f;
    out.yawDeg = 15.0f;
    out.pitchDeg = -18.0f;
    // quality.auto's budget against the hard-sun reference (docs/accuracy.md): the models are
    // small in the view, so their shadows are a few pixels wide and need a finer map than `default`.
    out.quality = QualityBudget{.maxShadowMisclassification = 0.002f, .minPsnrDb = 41.0f};
    return {};
}

// Night over a field of blocks and pillars (depth discontinuities everywhere) lit by
// `lights.count` animated point and spot lights.
Status buildLights(SceneBuilder& b, LoadedScene& out) {
    constexpr float kHalf = 20.0f;
    PENUMBRA_TRY(plane, b.mesh(makePlane(2.0f * kHalf + 4.0f, 2.0f * kHalf + 4.0f, 1), "ground"));
    PENUMBRA_TRY(cube, b.mesh(makeCube(1.0f), "cube"));
    PENUMBRA_TRY(sphere, b.mesh(makeUvSphere(1.0f, 32, 16), "sphere"));
    PENUMBRA_TRY(ground, b.material("ground", {0.5f, 0.5f, 0.5f}, 0.3f, 32.0f));
    PENUMBRA_TRY(stone, b.material("stone", {0.7f, 0.68f, 0.62f}, 0.2f, 16.0f));
    PENUMBRA_TRY(metal, b.material("metal", {0.6f, 0.6f, 0.65f}, 0.8f, 96.0f, PbrTerms{1.0f, 0.3f}));
    b.object("Ground", *plane, *ground, {0, 0, 0});
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) {
            const float x = -15.0f + 5.0f * float(i), z = -15.0f + 5.0f * float(j);
            const float h = 0.5f + 3.5f * float((i * 7 + j * 3) % 5) / 4.0f;
            if ((i + j) % 3 == 0)
                b.object("Ball", *sphere, *metal, {x, 0.8f, z}, glm::vec3(0.8f));
            else
                b.object("Block", *cube, *stone, {x, 0.5f * h, z}, glm::vec3(1.2f, h, 1.2f));
        }
    auto field = std::make_shared<LightField>(kHalf);
    out.update = [field](HierarchyContext& scene, const RenderSettings& s, double time) {
        field->update(scene, uint32_t(std::clamp(s.lights.count, 0, 65536)), s.lights.animate, time);
    };
    out.release = [field](HierarchyContext& scene) { field->release(scene); };
    out.focus = {0.0f, 0.0f, 0.0f};
    out.distance = 34.0f;
    out.yawDeg = 30.0f;
    out.pitchDeg = -38.0f;
    // Civil twilight: the sun 4 degrees down lights only the sky (SceneView::sunIntensity fades it).
    out.settings = {{"sun.elevation", "-4"}, {"sun.ambient", "0.05"}, {"post.exposure", "0.5"}};
    return {};
}

} // namespace

std::vector<DemoSceneInfo> demoScenes() {
    return {{"default", "ground plane and primitives casting shadows on each other, sky and sun"},
            {"terrain", "a heightmap grid from a function with spheres above it"},
            {"water", "a Gerstner sea at sunset with floating objects (Fresnel sky reflection, sun glints)"},
            {"hierarchy", "an orrery: parented transforms animated by per-tick callbacks"},
            {"models", "glTF models from the assimp test set (BoxTextured, 2CylinderEngine, ClearCoat)"},
            {"lights", "many animated point and spot lights over blocks at night (lights.count, render.pipeline)"},
            {"engine", "2CylinderEngine (assimp test set, 121k triangles drawn) on a ground plane, filling the view"},
            {"shapes53k", "53k triangles in 12 meshes, normals only: the size of the reference shadow-mapping sample"},
            {"city", "1,600 instanced blocks on 2.4 km with a street of posts at the camera: one shadow map fails, cascades do not"}};
}

Result<LoadedScene> buildDemoScene(const std::string& name, HierarchyContext& scene, RenderContext& render,
                                   const WaterSettings* water) {
    LoadedScene out;
    out.name = name;
    SceneBuilder b(scene, render, out);
    Status s;
    if (name == "default") s = buildDefault(b, out);
    else if (name == "terrain") s = buildTerrain(b, out);
    else if (name == "water") s = buildWater(b, out, render, water);
    else if (name == "hierarchy") s = buildOrrery(b, out);
    else if (name == "lights") s = buildLights(b, out);
    else if (name == "shapes53k") s = buildShapesScene(b, out);
    else if (name == "city") s = buildCityScene(b, out);
    else if (name == "grid65k") s = buildGridScene(b, out);
    else if (name == "engine" || name == "models") {
        Log quiet;
        quiet.setEchoLevel(LogLevel::Error);
        s = name == "engine" ? buildEngineScene(b, out, scene, render, quiet) : buildModels(b, out, scene, render, quiet);
    }
    else if (name.find('.') != std::string::npos) {
        s = Error{"--scene: '" + name + "': loading scene and glTF files is not implemented yet; "
                  "use a built-in scene (--list-scenes)"};
    } else {
        std::string names;
        for (const auto& d : demoScenes()) names += std::string(names.empty() ? "" : ", ") + d.name;
        s = Error{"--scene: unknown scene '" + name + "' (built-in scenes: " + names + ")"};
    }
    if (!s) {
        releaseScene(out, scene, render);
        return s.error();
    }
    addCameraAndSun(scene, out);
    return out;
}

void aimSun(HierarchyContext& scene, Entity sun, glm::vec3 toSun, glm::vec3 color, float intensity) {
    Transform* t = scene.get<Transform>(sun);
    Light* l = scene.get<Light>(sun);
    if (!t || !l) return;
    const glm::vec3 d = glm::normalize(toSun);
    const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    t->rotation = glm::quatLookAt(-d, up); // -Z along the light's travel, +Z toward the sun
    l->color = color;
    l->intensity = intensity;
}

} // namespace penumbra
