#version 460
// Floor probe: instance i is a screen-covering triangle at depth 1 - (i + 1) * params.x, so that
// each layer lies in front of the one before (every fragment passes the depth test).
layout(push_constant) uniform Push { mat4 transform; vec4 colour; vec4 params; } push;
layout(location = 0) out vec2 outUv;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    outUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 1.0 - float(gl_InstanceIndex + 1) * push.params.x, 1.0);
}
