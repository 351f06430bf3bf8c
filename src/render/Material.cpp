// SPDX-License-Identifier: MIT
#include "penumbra/render/Material.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

BlinnPhongTerms blinnPhongFromMetalRoughness(float metallic, float roughness) {
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    const float r = std::max(roughness, 0.05f);
    const float r2 = r * r;
    return {.specularStrength = (0.04f + (1.0f - 0.04f) * metallic) * (1.0f - roughness * 0.5f),
            .shininess = std::clamp(2.0f / (r2 * r2) - 2.0f, 2.0f, 2048.0f)};
}

float roughnessFromShininess(float shininess) {
    return std::clamp(std::pow(2.0f / (std::max(shininess, 0.0f) + 2.0f), 0.25f), 0.0f, 1.0f);
}

} // namespace penumbra
