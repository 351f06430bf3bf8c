#version 460
// Floor probe: kFetches texture reads per fragment from neighbouring texels (as a filter kernel
// reads them), of a colour texture (kGather = 0) or gathers of depth comparisons (kGather = 1).
layout(constant_id = 0) const uint kFetches = 1;
layout(constant_id = 1) const uint kGather = 0;
layout(set = 0, binding = 0) uniform sampler2D colourTexture;
layout(set = 0, binding = 1) uniform sampler2DShadow depthTexture;
layout(push_constant) uniform Push { mat4 transform; vec4 colour; vec4 params; } push;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 sum = vec4(0.0);
    for (uint i = 0; i < kFetches; ++i) {
        const vec2 uv = inUv + push.params.yz * vec2(float(i % 3u), float(i / 3u));
        if (kGather == 1) sum += textureGather(depthTexture, uv, 0.5);
        else sum += texture(colourTexture, uv);
    }
    outColor = sum;
}
