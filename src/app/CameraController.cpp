// SPDX-License-Identifier: MIT
#include "app/CameraController.h"

#include "penumbra/window/Window.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {

void CameraController::setOrbit(glm::vec3 focus, float distance, float yawDeg, float pitchDeg) {
    mFocus = focus;
    mDistance = distance;
    mYawDeg = yawDeg;
    mPitchDeg = pitchDeg;
    mFlyPosition = position();
}

glm::vec3 CameraController::forward() const {
    const float yaw = glm::radians(mYawDeg), pitch = glm::radians(mPitchDeg);
    // yaw 0 looks along -Z; positive yaw turns toward -X.
    return {-std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 CameraController::position() const {
    return mMode == Mode::Fly ? mFlyPosition : mFocus - forward() * mDistance;
}

void CameraController::update(const Window* window, double dt, Mode mode, float flySpeed) {
    if (mode != mMode) {
        // Switch without a jump: fly starts where orbit was; orbit re-centres in front.
        if (mode == Mode::Fly) mFlyPosition = position();
        else mFocus = mFlyPosition + forward() * mDistance;
        mMode = mode;
    }
    if (!window) return;
    const float step = static_cast<float>(dt);
    const glm::vec2 md = window->uiCapturesMouse() ? glm::vec2(0.0f) : window->mouseDelta();
    const float rotate = 0.25f; // degrees per pixel
    if (mMode == Mode::Orbit) {
        if (window->mouseDown(MouseButton::Left)) {
            mYawDeg -= md.x * rotate;
            mPitchDeg -= md.y * rotate;
        }
        if (window->mouseDown(MouseButton::Right)) {
            const glm::vec3 f = forward();
            const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
            const glm::vec3 up = glm::cross(right, f);
            mFocus += (-right * md.x + up * md.y) * (0.002f * mDistance);
        }
        if (!window->uiCapturesMouse()) mDistance *= std::pow(0.9f, window->scrollDelta());
        mDistance = std::clamp(mDistance, 0.2f, 5000.0f);
    } else {
        if (window->mouseDown(MouseButton::Right)) {
            mYawDeg -= md.x * rotate;
            mPitchDeg -= md.y * rotate;
        }
        if (!window->uiCapturesKeyboard()) {
            const glm::vec3 f = forward();
            const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
            glm::vec3 move(0.0f);
            if (window->keyDown(Key::W)) move += f;
            if (window->keyDown(Key::S)) move -= f;
            if (window->keyDown(Key::D)) move += right;
            if (window->keyDown(Key::A)) move -= right;
            if (window->keyDown(Key::E)) move.y += 1.0f;
            if (window->keyDown(Key::Q)) move.y -= 1.0f;
            const float speed = flySpeed * (window->keyDown(Key::LeftShift) ? 4.0f : 1.0f);
            if (glm::length(move) > 0.0f) mFlyPosition += glm::normalize(move) * speed * step;
        }
    }
    mPitchDeg = std::clamp(mPitchDeg, -89.0f, 89.0f);
}

void CameraController::apply(Transform& t) const {
    const glm::vec3 f = forward();
    t.position = position();
    t.rotation = glm::quatLookAt(f, glm::vec3(0, 1, 0));
    t.scale = glm::vec3(1.0f);
}

} // namespace penumbra
