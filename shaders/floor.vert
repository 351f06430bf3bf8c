#version 460
// Floor probe (`--bench floor`): vertices as given, in clip space, reading the position only
// (as the shadow pass does).
layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { mat4 transform; vec4 colour; vec4 params; } push;

void main() { gl_Position = push.transform * vec4(inPosition, 1.0); }
