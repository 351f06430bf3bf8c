#version 460
#extension GL_GOOGLE_include_directive : require
#include "ibl.glsl"
#include "gbuffer.glsl"
// The irradiance map (octahedral, ibl_lookup.glsl) from the 9 coefficients (Ramamoorthi and Hanrahan 2001: the cosine lobe's
// convolution scales band l by A0 = pi, A1 = 2 pi / 3, A2 = pi / 4), stored divided by pi: what a
// white Lambertian surface reflects. Small (SH9 is smooth); scene shaders read it with one fetch.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 1, binding = 1) readonly buffer Sh { vec4 sh[9]; };
layout(set = 1, binding = 2, rgba16f) uniform writeonly image2D outIrradiance;

void main() {
    ivec2 size = imageSize(outIrradiance);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    vec3 d = octDecode((vec2(px) + 0.5) / vec2(size) * 2.0 - 1.0);
    float b[9];
    sh9Basis(d, b);
    const float a[3] = float[3](3.14159265, 2.0943951, 0.78539816);
    vec3 e = vec3(0.0);
    for (int k = 0; k < 9; ++k) e += a[k == 0 ? 0 : k < 4 ? 1 : 2] * sh[k].rgb * b[k];
    imageStore(outIrradiance, px, vec4(max(e, vec3(0.0)) / 3.14159265, 1.0));
}
