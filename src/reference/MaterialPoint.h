// SPDX-License-Identifier: MIT
#pragma once
// A ReferenceMaterial at one surface point, its textures read as shaders/include/material.glsl
// reads them (written again from glTF 2.0's definitions, not shared with the shader): base colour
// x texture, metallic x B and roughness x G of the metallic-roughness texture (under Blinn-Phong
// mapped per point onto specular and shininess as blinnPhongFromMetalRoughness does), the normal
// map in the frame of the interpolated normal and tangent (tangent Gram-Schmidt-ed against the
// normal, bitangent cross(n, t) * sign(w)), emission albedo * emissive + emissiveColor x texture.
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

namespace penumbra {

struct MaterialPoint {
    // albedo, specular, shininess, model, metallic and roughness at this point; no textures.
    ReferenceMaterial constants;
    float opacity = 1.0f;
    glm::vec3 emission{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f}; // unit shading normal, on the same side as the input normal
};

// Whether any texture or non-opaque alpha makes the material vary over the surface.
bool hasTextures(const ReferenceMaterial& m);
bool hasAlpha(const ReferenceMaterial& m);

// `normal`: unit interpolated normal (front-face side); `tangent`: interpolated world tangent,
// xyz not normalised, w the bitangent sign (already flipped for mirroring transforms).
MaterialPoint evaluateMaterial(const ReferenceMaterial& m, glm::vec2 uv, glm::vec3 normal, glm::vec4 tangent);
// opacity x the base colour texture's alpha at uv.
float opacityAt(const ReferenceMaterial& m, glm::vec2 uv);
// Whether a surface point of opacity `opacity` exists for a ray whose uniform number is `u`
// (Opaque: always; Mask: opacity >= cutoff; Blend: u < opacity).
bool surfacePresent(const ReferenceMaterial& m, float opacity, float u);

} // namespace penumbra
