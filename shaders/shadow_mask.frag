#version 460
#extension GL_GOOGLE_include_directive : require
#include "interop.h"

// The cut-out of a masked material in the shadow map: the same opacity test as scene.frag's.
layout(constant_id = 0) const bool kAlbedoMap = false;
layout(set = 1, binding = 0) uniform sampler2D albedoTexture;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec2 inUv;

void main() {
    float opacity = draw.baseColor.a;
    if (kAlbedoMap) opacity *= texture(albedoTexture, inUv).a;
    if (opacity < draw.material.z) discard;
}
