// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ResourceHandles.h"
#include "penumbra/hierarchy/Entity.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <functional>
#include <string>

namespace penumbra {

// Local TRS relative to the parent. world is written by HierarchyContext::updateTransforms();
// treat it as read-only.
struct Transform {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // w, x, y, z
    glm::vec3 scale{1.0f};
    glm::mat4 world{1.0f};

    // translate(position) * rotate(rotation) * scale(scale).
    glm::mat4 local() const {
        glm::mat4 m = glm::mat4_cast(rotation);
        m[0] *= scale.x;
        m[1] *= scale.y;
        m[2] *= scale.z;
        m[3] = glm::vec4(position, 1.0f);
        return m;
    }
};

struct Render {
    MeshHandle mesh;
    MaterialHandle material;
    bool castShadows = true;
};

enum class LightType { Directional, Point, Spot };

// Directional and spot lights shine along the entity's world -Z axis.
struct Light {
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 10.0f;
    float innerConeRad = 0.3f;
    float outerConeRad = 0.5f;
};

// Looks along the entity's world -Z axis with +Y up.
struct Camera {
    float verticalFovRad = glm::radians(60.0f);
    float nearPlane = 0.05f;
    float farPlane = 500.0f;
};

struct Name {
    std::string value;
};

// Called once per updateTransforms() before world matrices are computed; may edit the Transform.
using TickCallback = std::function<void(Entity, Transform&, double timeSeconds, double dt)>;

struct Tick {
    TickCallback callback;
};

} // namespace penumbra
