// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/render/RenderSettings.h"

namespace penumbra {

struct CameraSettings {
    int mode = 0; // 0 orbit, 1 fly
    float verticalFovDeg = 55.0f;
    float moveSpeed = 6.0f;
};

// Binds every user-tunable value to a dotted key: the one list that `--set`, the editor and
// (later) scene files share.
void bindSettings(ParameterRegistry& registry, RenderSettings& render, CameraSettings& camera);

} // namespace penumbra
