// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/ResourceHandles.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace penumbra {

enum class CullMode : uint8_t { None, Back, Front };
enum class BlendMode : uint8_t { Opaque, Alpha };
enum class PassKind : uint8_t { Scene };
// Which vertex attributes the material's vertex shader reads.
enum class VertexLayout : uint8_t { Full, PositionOnly };

// A material is a pipeline (shaders + fixed-function description; shared by every material with
// the same description) plus its parameters.
struct MaterialDesc {
    std::string name = "material";
    std::string vertexShader = "scene.vert";
    std::string fragmentShader = "scene.frag";
    VertexLayout vertexLayout = VertexLayout::Full;
    CullMode cull = CullMode::Back;
    bool depthTest = true;
    bool depthWrite = true;
    BlendMode blend = BlendMode::Opaque;
    PassKind pass = PassKind::Scene;

    glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f}; // linear
    float specularStrength = 0.5f;
    float shininess = 32.0f;
    float emissive = 0.0f;
    TextureHandle albedoTexture; // null: base colour only
};

} // namespace penumbra
