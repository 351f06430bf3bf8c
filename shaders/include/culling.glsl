// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_CULLING_GLSL
#define PENUMBRA_CULLING_GLSL
// Conservative light-versus-cell tests in view space (camera looking down -Z). Needs common.glsl.

// View-space point under window coordinate `px` at positive view depth `depth`.
vec3 viewPointAt(vec2 px, float depth) {
    vec2 ndc = px / vec2(frame.debug.yz) * 2.0 - 1.0;
    vec4 q = frame.invProj * vec4(ndc, 0.0, 1.0); // on the near plane
    vec3 ray = q.xyz / q.w;
    return ray * (depth / -ray.z);
}

// Bounding box of the frustum piece over the pixel rectangle [p0, p1] between view depths
// z0 <= z1, widened by a relative margin so rounding never loses a light.
void frustumPieceBounds(vec2 p0, vec2 p1, float z0, float z1, out vec3 lo, out vec3 hi) {
    lo = vec3(1e30);
    hi = vec3(-1e30);
    for (int i = 0; i < 8; ++i) {
        vec2 px = vec2((i & 1) != 0 ? p1.x : p0.x, (i & 2) != 0 ? p1.y : p0.y);
        vec3 q = viewPointAt(px, (i & 4) != 0 ? z1 : z0);
        lo = min(lo, q);
        hi = max(hi, q);
    }
    vec3 margin = 1e-3 * max(abs(lo), abs(hi)) + 1e-4;
    lo -= margin;
    hi += margin;
}

// Whether the light's range sphere touches the box (view space).
bool lightTouchesBox(GpuLight light, vec3 lo, vec3 hi) {
    float range = light.positionRange.w;
    if (!(range > 0.0)) return false;
    vec3 c = (frame.view * vec4(light.positionRange.xyz, 1.0)).xyz;
    vec3 d = max(lo - c, vec3(0.0)) + max(c - hi, vec3(0.0));
    float r = range * 1.0001 + 1e-4;
    return dot(d, d) <= r * r;
}

// Positive view depth of a depth-buffer value.
float linearDepth(float d) {
    vec4 q = frame.invProj * vec4(0.0, 0.0, d, 1.0);
    return -q.z / q.w;
}
#endif
