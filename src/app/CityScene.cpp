// SPDX-License-Identifier: MIT
#include "app/CityScene.h"

#include "app/SceneBuilder.h"
#include "penumbra/hierarchy/Primitives.h"

#include <array>
#include <cstdint>

namespace penumbra {
namespace {

// A reproducible value in [0, 1) for grid cell (i, j) and channel k.
float cellHash(int i, int j, int k) {
    uint32_t h = uint32_t(i * 73856093) ^ uint32_t(j * 19349663) ^ uint32_t(k * 83492791);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xFFFFFFu) / float(0x1000000u);
}

constexpr float kPitch = 60.0f; // block grid, metres
constexpr int kHalfCount = 20;  // blocks at x, z = kPitch * (i + 0.5), i in -20..19

} // namespace

std::vector<CityBox> cityLayout() {
    std::vector<CityBox> out;
    const float side = 2.0f * kPitch * kHalfCount;
    out.push_back({{0, 0, 0}, {side, 1.0f, side}, 0, true});
    for (int i = -kHalfCount; i < kHalfCount; ++i)
        for (int j = -kHalfCount; j < kHalfCount; ++j) {
            const float x = kPitch * (float(i) + 0.5f), z = kPitch * (float(j) + 0.5f);
            const float w = 24.0f + 16.0f * cellHash(i, j, 0), d = 24.0f + 16.0f * cellHash(i, j, 1);
            const float h = 8.0f + 82.0f * cellHash(i, j, 2) * cellHash(i, j, 3);
            out.push_back({{x, 0.5f * h, z}, {w, h, d}, 1 + int(cellHash(i, j, 4) * 3.0f) % 3});
        }
    // The street at x = 0 between the two middle columns of blocks: posts and benches near the camera.
    for (int k = 0; k < 30; ++k) {
        const float z = 20.0f - 6.0f * float(k);
        for (float s : {-7.0f, 7.0f}) {
            out.push_back({{s, 1.25f, z}, {0.2f, 2.5f, 0.2f}, 4});
            if (k % 2 == 0) out.push_back({{s * 0.8f, 0.25f, z - 3.0f}, {0.6f, 0.5f, 2.0f}, 1});
        }
    }
    return out;
}

glm::vec3 cityAlbedo(int material) {
    constexpr std::array<glm::vec3, kCityMaterials> albedo = {
        glm::vec3(0.32f, 0.32f, 0.3f), glm::vec3(0.7f, 0.68f, 0.62f), glm::vec3(0.62f, 0.34f, 0.26f),
        glm::vec3(0.35f, 0.45f, 0.55f), glm::vec3(0.55f, 0.55f, 0.58f)};
    return albedo[size_t(material % kCityMaterials)];
}

glm::vec2 cityPbr(int material) {
    constexpr std::array<glm::vec2, kCityMaterials> pbr = {glm::vec2(0.0f, 0.9f), glm::vec2(0.0f, 0.8f),
                                                           glm::vec2(0.0f, 0.75f), glm::vec2(0.3f, 0.35f),
                                                           glm::vec2(1.0f, 0.4f)};
    return pbr[size_t(material % kCityMaterials)];
}

Status buildCityScene(SceneBuilder& b, LoadedScene& out) {
    const std::vector<CityBox> layout = cityLayout();
    PENUMBRA_TRY(plane, b.mesh(makePlane(layout[0].scale.x, layout[0].scale.z, 1), "ground"));
    PENUMBRA_TRY(cube, b.mesh(makeCube(1.0f), "cube"));
    const char* names[kCityMaterials] = {"asphalt", "concrete", "brick", "glass", "metal"};
    std::array<MaterialHandle, kCityMaterials> materials{};
    for (int m = 0; m < kCityMaterials; ++m) {
        const glm::vec2 pbr = cityPbr(m);
        PENUMBRA_TRY(h, b.material(names[m], cityAlbedo(m), 0.1f, 16.0f, PbrTerms{pbr.x, pbr.y}));
        materials[size_t(m)] = *h;
    }
    for (const CityBox& box : layout) {
        if (box.ground) b.object("Ground", *plane, materials[0], box.position);
        else b.object(box.material == 4 ? "Post" : "Block", *cube, materials[size_t(box.material)], box.position, box.scale);
    }
    out.focus = {0.0f, 2.0f, -10.0f};
    out.distance = 22.0f;
    out.yawDeg = 0.0f;
    out.pitchDeg = -10.0f;
    out.farPlane = 3000.0f;
    // Over a 1.7 km view the uniform part of the default lambda (0.75) stretches the first
    // cascade to 100 m; 0.9 ends it at 40 m (docs/accuracy.md, --bench cascades).
    out.settings = {{"shadow.cascadeLambda", "0.9"}};
    return {};
}

} // namespace penumbra
