#version 460
#extension GL_GOOGLE_include_directive : require
#include "ibl.glsl"
// Projects the environment cube on the 9 real spherical harmonics of l <= 2: every texel of one
// mip level, weighted by its solid angle (a direct sum). One invocation: 6 x 16^2 texels.
layout(local_size_x = 1) in;
layout(set = 1, binding = 4) uniform samplerCube environment;
layout(std430, set = 1, binding = 1) writeonly buffer Sh { vec4 sh[9]; };
layout(push_constant) uniform Push { vec4 params; }; // x = mip level, y = its size

void main() {
    float size = params.y;
    vec3 sum[9];
    for (int k = 0; k < 9; ++k) sum[k] = vec3(0.0);
    for (uint face = 0u; face < 6u; ++face)
        for (float y = 0.0; y < size; y += 1.0)
            for (float x = 0.0; x < size; x += 1.0) {
                vec3 d = cubeDirection(face, vec2(x, y), size);
                vec3 l = textureLod(environment, d, params.x).rgb * cubeTexelSolidAngle(vec2(x, y), size);
                float b[9];
                sh9Basis(d, b);
                for (int k = 0; k < 9; ++k) sum[k] += l * b[k];
            }
    for (int k = 0; k < 9; ++k) sh[k] = vec4(sum[k], 0.0);
}
