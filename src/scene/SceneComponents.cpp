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
    desc.metallic = m.metallic;
    desc.roughness = m.roughness;
    desc.occlusion = m.occlusion;
    desc.specularStrength = m.specular;
    desc.shininess = m.shininess;
    desc.emissive = m.emissive;
    desc.cull = toCullMode(m.cull);
    desc.blend = m.blend == MaterialBlend::Alpha  ? BlendMode::Alpha
                 : m.blend == MaterialBlend::Mask ? BlendMode::Mask
                                                  : BlendMode::Opaque;
    desc.alphaCutoff = m.alphaCutoff;
    // Blended surfaces keep writing depth: the sky is drawn after the scene's draws and would
    // otherwise paint over them (draws are not sorted back to front yet).
    desc.depthWrite = true;
    desc.albedoTexture = albedo;
    return desc;
}

} // namespace penumbra
