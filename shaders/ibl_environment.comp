#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky_luts.glsl"
#include "ibl.glsl"
// The sky (environmentRadiance: the physical LUT sky or the painted gradient, without the sun's
// disc, whose light comes from the sun itself) into mip 0 of the environment cube.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 0, rgba16f) uniform writeonly image2DArray outEnvironment;

void main() {
    ivec3 size = imageSize(outEnvironment);
    ivec3 px = ivec3(gl_GlobalInvocationID);
    if (px.x >= size.x || px.y >= size.y) return;
    vec3 d = cubeDirection(uint(px.z), vec2(px.xy), float(size.x));
    imageStore(outEnvironment, px, vec4(environmentRadiance(d), 1.0));
}
