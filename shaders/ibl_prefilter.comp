#version 460
#extension GL_GOOGLE_include_directive : require
#include "ibl.glsl"
#include "gbuffer.glsl"
// One mip of the prefiltered GGX environment (an octahedral map, ibl_lookup.glsl) (Karis 2013's split sum, n = v = r): GGX-distributed
// half vectors over a Hammersley set, each lookup from the environment's mip whose texels cover
// the sample's share of the lobe (Colbert and Krivanek 2007's filtered importance sampling), the
// sum weighted by N.L.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 4) uniform samplerCube environment;
layout(set = 1, binding = 3, rgba16f) uniform writeonly image2D outPrefiltered;
layout(push_constant) uniform Push { vec4 params; }; // x = roughness, y = samples, z = environment's mip-0 size
const float kPi = 3.14159265;

float radicalInverse(uint bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

void main() {
    ivec2 size = imageSize(outPrefiltered);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (px.x >= size.x || px.y >= size.y) return;
    vec3 n = octDecode((vec2(px) + 0.5) / vec2(size) * 2.0 - 1.0);
    float r = max(params.x, 0.045);
    float a2 = r * r * r * r;
    uint samples = uint(params.y);
    vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 tx = normalize(cross(up, n)), ty = cross(n, tx);
    float texelSolidAngle = 4.0 * kPi / (6.0 * params.z * params.z);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < samples; ++i) {
        float u = (float(i) + 0.5) / float(samples);
        float phi = 2.0 * kPi * radicalInverse(i);
        float cosH = sqrt((1.0 - u) / (1.0 + (a2 - 1.0) * u));
        float sinH = sqrt(max(1.0 - cosH * cosH, 0.0));
        vec3 h = tx * (sinH * cos(phi)) + ty * (sinH * sin(phi)) + n * cosH;
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nl = dot(n, l);
        if (nl <= 0.0) continue;
        // pdf of l with n = v: D(h) N.H / (4 V.H) = D / 4.
        float k = cosH * cosH * (a2 - 1.0) + 1.0;
        float pdf = a2 / (kPi * k * k) * 0.25;
        float lod = 0.5 * log2(1.0 / (float(samples) * pdf) / texelSolidAngle) + 1.0;
        sum += textureLod(environment, l, max(lod, 0.0)).rgb * nl;
        weight += nl;
    }
    imageStore(outPrefiltered, px, vec4(sum / max(weight, 1e-6), 1.0));
}
