// SPDX-License-Identifier: MIT
#include "app/LightField.h"

#include "penumbra/hierarchy/Components.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace penumbra {
namespace {

float fract(double x) { return float(x - std::floor(x)); }

// Fully saturated colour of hue h in [0, 1).
glm::vec3 hueColor(float h) {
    const glm::vec3 k = glm::abs(glm::fract(glm::vec3(h) + glm::vec3(0.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f);
    return glm::clamp(k - 1.0f, 0.0f, 1.0f);
}

} // namespace

LightField::Placement LightField::place(uint32_t index, uint32_t count, float halfSize) {
    // R2 sequence (Roberts 2018): g = 1.32471795724 (the plastic number).
    constexpr double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
    Placement p;
    const float u = fract(0.5 + a1 * index), v = fract(0.5 + a2 * index);
    const float side = 2.0f * halfSize;
    p.range = std::sqrt(kCoverage * side * side / (3.14159265f * float(std::max(count, 1u))));
    const float height = std::clamp(0.35f * p.range, 0.05f, 3.0f);
    p.anchor = {(u - 0.5f) * side, height, (v - 0.5f) * side};
    p.orbitRadius = 0.3f * p.range;
    p.angularSpeed = 0.4f + 0.8f * fract(0.618033988749895 * index);
    p.phase = 6.2831853f * fract(0.381966011250105 * index);
    p.color = 0.2f + 0.8f * hueColor(fract(0.618033988749895 * index + 0.13));
    p.spot = index % 4 == 3;
    return p;
}

glm::vec3 LightField::position(const Placement& p, double time) {
    const float a = p.phase + float(time) * p.angularSpeed;
    return p.anchor + glm::vec3(std::cos(a), 0.0f, std::sin(a)) * p.orbitRadius;
}

void LightField::update(HierarchyContext& scene, uint32_t count, bool animate, double time) {
    while (mLights.size() > count) {
        scene.destroyEntity(mLights.back());
        mLights.pop_back();
    }
    if (mPlacements.size() != count) {
        mPlacements.resize(count);
        for (uint32_t i = 0; i < count; ++i) mPlacements[i] = place(i, count, mHalfSize);
        for (size_t i = 0; i < mLights.size(); ++i)
            if (Light* l = scene.get<Light>(mLights[i])) l->range = mPlacements[i].range;
    }
    // Spots look down: -Z turned onto -Y.
    const glm::quat down = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    while (mLights.size() < count) {
        const Placement& p = mPlacements[mLights.size()];
        Entity e = scene.createEntity("Light " + std::to_string(mLights.size()));
        scene.add(e, Transform{.position = position(p, 0.0), .rotation = p.spot ? down : glm::quat(1, 0, 0, 0)});
        scene.add(e, Light{.type = p.spot ? LightType::Spot : LightType::Point,
                           .color = p.color,
                           .intensity = 3.0f,
                           .range = p.range,
                           .innerConeRad = glm::radians(25.0f),
                           .outerConeRad = glm::radians(40.0f)});
        mLights.push_back(e);
    }
    const double t = animate ? time : 0.0;
    for (size_t i = 0; i < mLights.size(); ++i)
        if (Transform* tr = scene.get<Transform>(mLights[i])) tr->position = position(mPlacements[i], t);
}

void LightField::release(HierarchyContext& scene) {
    for (Entity e : mLights) scene.destroyEntity(e);
    mLights.clear();
    mPlacements.clear();
}

} // namespace penumbra
