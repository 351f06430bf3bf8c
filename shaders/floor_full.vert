#version 460
// Floor probe: as floor.vert, reading every attribute of the engine's 48-byte vertex (so their
// fetch is paid, as in the scene pass).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(push_constant) uniform Push { mat4 transform; vec4 colour; vec4 params; } push;

void main() {
    // Folded into the position so that no attribute is dead code; params.w is 0 at run time.
    const vec3 rest = inNormal + vec3(inUv, 0.0) + inTangent.xyz * inTangent.w;
    gl_Position = push.transform * vec4(inPosition + push.params.w * rest, 1.0);
}
