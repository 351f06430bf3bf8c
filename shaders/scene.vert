#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "shadow_coord.glsl"
#include "instance.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;


layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outTangent; // xyz world tangent, w handedness (read only with a normal map)
// Per vertex: the normal offset and bias follow the geometric normal, not a normal map's.
layout(location = 4) out vec3 outShadowCoord;

void main() {
    mat4 model = instanceModel();
    vec4 world = model * vec4(inPosition, 1.0);
    mat3 linear = mat3(model);
    outWorldPos = world.xyz;
    outNormal = transpose(inverse(linear)) * inNormal;
    outUv = inUv;
    // A mirroring transform turns the bitangent cross(n, t) around: flip the handedness with it.
    outTangent = vec4(linear * inTangent.xyz, determinant(linear) < 0.0 ? -inTangent.w : inTangent.w);
    outShadowCoord = kCascades > 1 ? vec3(0.0) : shadowCoord(world.xyz, normalize(outNormal));
    gl_Position = frame.viewProj * world;
}
