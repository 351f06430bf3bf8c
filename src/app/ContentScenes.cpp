// SPDX-License-Identifier: MIT
#include "app/ContentScenes.h"

#include "app/ModelInstantiator.h"
#include "app/SceneBuilder.h"
#include "penumbra/hierarchy/Primitives.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

Result<PlacedModel> placeModel(const std::string& path, glm::vec3 where, float radius, HierarchyContext& scene,
                               RenderContext& render, Log& log, LoadedScene& out) {
    auto m = instantiateModel(path, scene, render, log);
    if (!m) return Error{m.error().message + " (the models come from the Debian package assimp-testmodels)"};
    scene.destroyEntity(m->camera);
    scene.destroyEntity(m->sun);
    const glm::vec3 lo = m->boundsMin, hi = m->boundsMax;
    const float scale = radius / std::max(0.5f * glm::length(hi - lo), 1e-6f);
    const glm::vec3 anchor{0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z)};
    Entity place = scene.createEntity("Model " + path.substr(path.find_last_of('/') + 1));
    scene.add(place, Transform{.position = where - anchor * scale, .scale = glm::vec3(scale)});
    out.entities.push_back(place);
    for (Entity e : m->entities) {
        if (e == m->camera || e == m->sun || !scene.isAlive(e)) continue;
        if (!scene.parent(e)) scene.setParent(e, place);
        out.entities.push_back(e);
    }
    out.meshes.insert(out.meshes.end(), m->meshes.begin(), m->meshes.end());
    out.materials.insert(out.materials.end(), m->materials.begin(), m->materials.end());
    out.textures.insert(out.textures.end(), m->textures.begin(), m->textures.end());
    return PlacedModel{where + (lo - anchor) * scale, where + (hi - anchor) * scale};
}

Status buildEngineScene(SceneBuilder& b, LoadedScene& out, HierarchyContext& scene, RenderContext& render, Log& log) {
    constexpr float kRadius = 3.0f;
    PENUMBRA_TRY(plane, b.mesh(makePlane(8.0f * kRadius, 8.0f * kRadius, 1), "ground"));
    PENUMBRA_TRY(ground, b.material("ground", {0.4f, 0.4f, 0.37f}, 0.1f, 16.0f));
    b.object("Ground", *plane, *ground, {0, 0, 0});
    auto placed = placeModel("/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
                             {0.0f, 0.0f, 0.0f}, kRadius, scene, render, log, out);
    if (!placed) return placed.error();
    out.focus = 0.5f * (placed->boundsMin + placed->boundsMax);
    out.distance = 1.45f * kRadius;
    out.yawDeg = 20.0f;
    out.pitchDeg = -24.0f;
    out.settings = {{"sun.elevation", "50"}, {"sun.azimuth", "150"}};
    return {};
}

namespace {

// A sphere whose radius is modulated by a few low-frequency waves (seeded), normals recomputed.
MeshData makeLumpySphere(uint32_t seed) {
    MeshData mesh = makeUvSphere(1.0f, 64, 36);
    const float a = 0.6f + 0.37f * float(seed % 5), b = 1.3f + 0.53f * float(seed % 3);
    for (Vertex& v : mesh.vertices) {
        const glm::vec3 n = v.position;
        const float bump = 0.12f * std::sin(3.0f * n.x * a + float(seed)) * std::cos(2.0f * n.z * b) +
                           0.06f * std::sin(7.0f * n.y + 0.5f * float(seed));
        v.position = n * (1.0f + bump);
    }
    generateNormals(mesh);
    mesh.computeBounds();
    return mesh;
}

} // namespace

Status buildShapesScene(SceneBuilder& b, LoadedScene& out) {
    auto height = [](float u, float v) { return 0.35f * std::sin(u * 11.0f) * std::cos(v * 9.0f); };
    PENUMBRA_TRY(terrain, b.mesh(makeHeightmapGrid(48, 40, 24.0f, 20.0f, height), "terrain"));
    PENUMBRA_TRY(ground, b.material("ground", {0.42f, 0.4f, 0.36f}, 0.1f, 16.0f));
    b.object("Terrain", *terrain, *ground, {0, 0, 0});
    const glm::vec3 colours[4] = {{0.75f, 0.2f, 0.15f}, {0.2f, 0.35f, 0.8f}, {0.85f, 0.8f, 0.7f}, {0.85f, 0.62f, 0.2f}};
    for (uint32_t i = 0; i < 11; ++i) {
        PENUMBRA_TRY(mesh, b.mesh(makeLumpySphere(i), "shape " + std::to_string(i)));
        PENUMBRA_TRY(material, b.material("shape " + std::to_string(i), colours[i % 4], 0.4f, 48.0f));
        // Two staggered rows across the ground, sizes varied so that they shadow each other.
        const float x = -8.0f + 1.6f * float(i);
        const float z = (i % 2 == 0) ? -1.5f : 1.5f;
        const float s = 0.9f + 0.3f * float((i * 7) % 4);
        b.object("Shape " + std::to_string(i), *mesh, *material, {x, s + 0.2f, z}, glm::vec3(s));
    }
    out.focus = {0.0f, 1.0f, 0.0f};
    out.distance = 21.0f;
    out.yawDeg = 0.0f;
    out.pitchDeg = -22.0f;
    out.settings = {{"sun.elevation", "40"}, {"sun.azimuth", "120"}};
    return {};
}

Status buildGridScene(SceneBuilder& b, LoadedScene& out) {
    constexpr int kSide = 256;
    constexpr float kCell = 2.0f;
    PENUMBRA_TRY(plane, b.mesh(makePlane(kSide * kCell + 4.0f, kSide * kCell + 4.0f, 1), "ground"));
    PENUMBRA_TRY(cube, b.mesh(makeCube(1.0f), "cube"));
    PENUMBRA_TRY(ground, b.material("ground", {0.4f, 0.4f, 0.37f}, 0.1f, 16.0f));
    PENUMBRA_TRY(stone, b.material("stone", {0.7f, 0.68f, 0.62f}, 0.2f, 16.0f));
    b.object("Ground", *plane, *ground, {0, 0, 0});
    for (int i = 0; i < kSide; ++i)
        for (int j = 0; j < kSide; ++j) {
            const float h = 0.5f + float((i * 7 + j * 13) % 5) * 0.3f;
            b.object("Cube", *cube, *stone, {(float(i) - kSide / 2 + 0.5f) * kCell, 0.5f * h, (float(j) - kSide / 2 + 0.5f) * kCell},
                     glm::vec3(1.0f, h, 1.0f));
        }
    const float corner = -0.5f * kSide * kCell;
    // Over one corner, looking down into it: a few hundred of the cubes are in view.
    out.focus = {corner + 24.0f, 0.0f, corner + 24.0f};
    out.distance = 30.0f;
    out.yawDeg = 45.0f;
    out.pitchDeg = -45.0f;
    out.settings = {{"sun.elevation", "45"}, {"sun.azimuth", "30"}};
    return {};
}

} // namespace penumbra
