#version 460
// Floor probe: one flat colour, the least a colour-writing fragment can do.
layout(push_constant) uniform Push { mat4 transform; vec4 colour; vec4 params; } push;
layout(location = 0) out vec4 outColor;

void main() { outColor = push.colour; }
