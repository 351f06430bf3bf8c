// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_IBL_GLSL
#define PENUMBRA_IBL_GLSL
// Image-based lighting from the sky (IblPass): cube-map texel directions for the passes that
// build it, and the lookups the scene's shading makes.

// Unit direction of the centre of texel (x, y) of `face` of a size x size cube face, Vulkan's
// face selection (faces +X, -X, +Y, -Y, +Z, -Z).
vec3 cubeDirection(uint face, vec2 texel, float size) {
    vec2 uv = (texel + 0.5) / size * 2.0 - 1.0;
    vec3 d;
    if (face == 0u) d = vec3(1.0, -uv.y, -uv.x);
    else if (face == 1u) d = vec3(-1.0, -uv.y, uv.x);
    else if (face == 2u) d = vec3(uv.x, 1.0, uv.y);
    else if (face == 3u) d = vec3(uv.x, -1.0, -uv.y);
    else if (face == 4u) d = vec3(uv.x, -uv.y, 1.0);
    else d = vec3(-uv.x, -uv.y, -1.0);
    return normalize(d);
}

// Solid angle of that texel (the exact area integral of the cube face projected on the sphere).
float cubeTexelSolidAngle(vec2 texel, float size) {
    vec2 a = texel / size * 2.0 - 1.0, b = (texel + 1.0) / size * 2.0 - 1.0;
    #define PENUMBRA_AREA(x, y) atan((x) * (y), sqrt((x) * (x) + (y) * (y) + 1.0))
    return PENUMBRA_AREA(a.x, a.y) - PENUMBRA_AREA(a.x, b.y) - PENUMBRA_AREA(b.x, a.y) + PENUMBRA_AREA(b.x, b.y);
    #undef PENUMBRA_AREA
}

// Real spherical harmonics up to l = 2, in the usual order (Y00, Y1-1, Y10, Y11, Y2-2 .. Y22).
void sh9Basis(vec3 d, out float y[9]) {
    y[0] = 0.282095;
    y[1] = 0.488603 * d.y;
    y[2] = 0.488603 * d.z;
    y[3] = 0.488603 * d.x;
    y[4] = 1.092548 * d.x * d.y;
    y[5] = 1.092548 * d.y * d.z;
    y[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    y[7] = 1.092548 * d.x * d.z;
    y[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}
#endif
