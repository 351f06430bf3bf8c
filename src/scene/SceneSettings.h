// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ParameterRegistry.h"
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <string>

namespace penumbra {

// Applies the scene's "settings" through registry.set(), all or nothing: on the first unknown
// key or bad value every parameter already set is put back and the error reads
// "nameForErrors: /settings/key: reason" (with near matches for an unknown key).
Status applySceneSettings(const SceneDescription& scene, ParameterRegistry& registry, const std::string& nameForErrors);

} // namespace penumbra
