// SPDX-License-Identifier: MIT
#include "scene/SceneComponents.h"

namespace penumbra {
namespace {

CullMode toCullMode(MaterialCull cull) {
    switch (cull) {
    case MaterialCull::None: return CullMode::None;
    case MaterialCull::Front: return CullMode::Front;
    case MaterialCull::Back: break;
    }
    return CullMode::Back;
}

} // namespace

MaterialDesc gpuMaterialDesc(const MaterialDescription& m, TextureHandle albedo) {
    MaterialDesc desc;
    desc.name = m.name;
    desc.baseColor = glm::vec4(m.baseColor, m.opacity);
    desc.specularStrength = m.specular;
    desc.shininess = m.shininess;
    desc.emissive = m.emissive;
    desc.cull = toCullMode(m.cull);
    desc.blend = m.blend == MaterialBlend::Alpha ? BlendMode::Alpha : BlendMode::Opaque;
    desc.depthWrite = m.blend != MaterialBlend::Alpha; // blended surfaces must not hide what is behind them
    desc.albedoTexture = albedo;
    return desc;
}

} // namespace penumbra
