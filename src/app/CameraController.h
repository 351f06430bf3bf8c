// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/hierarchy/Components.h"

namespace penumbra {

class Window;

// Orbit (left drag rotates, right drag pans, wheel zooms) and fly (right drag looks, WASD moves,
// Q/E down/up, Shift faster) cameras, both driven by delta time. Writes the camera Transform.
class CameraController {
public:
    enum class Mode { Orbit = 0, Fly = 1 };

    void setOrbit(glm::vec3 focus, float distance, float yawDeg, float pitchDeg);
    // window may be null (headless): then the camera only follows its state.
    void update(const Window* window, double dt, Mode mode, float flySpeed);
    void apply(Transform& transform) const;
    glm::vec3 position() const;
    // Orbit state (for saving the view with a scene).
    glm::vec3 focus() const { return mFocus; }
    float distance() const { return mDistance; }
    float yawDeg() const { return mYawDeg; }
    float pitchDeg() const { return mPitchDeg; }

private:
    glm::vec3 forward() const;

    Mode mMode = Mode::Orbit;
    glm::vec3 mFocus{0.0f};
    float mDistance = 10.0f;
    float mYawDeg = 0.0f;
    float mPitchDeg = -20.0f;
    glm::vec3 mFlyPosition{0.0f};
};

} // namespace penumbra
