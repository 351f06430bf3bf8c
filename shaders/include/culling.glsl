// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_CULLING_GLSL
#define PENUMBRA_CULLING_GLSL
// Conservative light-versus-cell tests in view space (camera looking down -Z). Needs common.glsl.

// The frustum piece over a pixel rectangle between two view depths: its bounding box and its
// four side planes through the eye (unit normals pointing inward). A sphere is kept when it
// touches the box and lies on the inner side of every plane: both tests are conservative, the
// box alone is loose for the long thin off-axis pieces of tiles and far clusters.
struct Cell {
    vec3 lo;
    vec3 hi;
    vec3 planes[4];
};

// View-space point under window coordinate `px` at positive view depth `depth`.
vec3 viewPointAt(vec2 px, float depth) {
    vec2 ndc = px / vec2(frame.debug.yz) * 2.0 - 1.0;
    vec4 q = frame.invProj * vec4(ndc, 0.0, 1.0); // on the near plane
    vec3 ray = q.xyz / q.w;
    return ray * (depth / -ray.z);
}

// The piece over the pixel rectangle [p0, p1] between view depths z0 <= z1; the box is widened
// by a relative margin so rounding never loses a light.
Cell frustumPiece(vec2 p0, vec2 p1, float z0, float z1) {
    Cell cell;
    // Corner rays (at view depth 1) counter-clockwise around the rectangle; each side plane holds
    // two of them, and the piece's eight corners are the rays scaled to z0 and z1. The ray under
    // a pixel is affine in the pixel for a perspective projection, so the centre ray is their mean.
    vec3 r[4] = vec3[4](viewPointAt(p0, 1.0), viewPointAt(vec2(p1.x, p0.y), 1.0), viewPointAt(p1, 1.0),
                        viewPointAt(vec2(p0.x, p1.y), 1.0));
    cell.lo = vec3(1e30);
    cell.hi = vec3(-1e30);
    for (int i = 0; i < 4; ++i) {
        cell.lo = min(cell.lo, min(r[i] * z0, r[i] * z1));
        cell.hi = max(cell.hi, max(r[i] * z0, r[i] * z1));
    }
    vec3 margin = 1e-3 * max(abs(cell.lo), abs(cell.hi)) + 1e-4;
    cell.lo -= margin;
    cell.hi += margin;
    vec3 centre = 0.25 * (r[0] + r[1] + r[2] + r[3]);
    for (int i = 0; i < 4; ++i) {
        vec3 n = normalize(cross(r[i], r[(i + 1) & 3]));
        cell.planes[i] = dot(n, centre) < 0.0 ? -n : n;
    }
    return cell;
}

// The light's bounding sphere (view space), computed on the CPU once a frame (LightBuffers): a
// point light's range sphere, a spot's sphere around its cone; widened so rounding loses nothing.
// Radius <= 0: the light reaches nothing.
vec4 cullingSphere(GpuLight light) {
    return light.viewBounds.w > 0.0 ? vec4(light.viewBounds.xyz, light.viewBounds.w * 1.0001 + 1e-4) : vec4(0.0, 0.0, 0.0, -1.0);
}

bool sphereTouchesBox(vec4 s, vec3 lo, vec3 hi) {
    vec3 d = max(lo - s.xyz, vec3(0.0)) + max(s.xyz - hi, vec3(0.0));
    return s.w > 0.0 && dot(d, d) <= s.w * s.w;
}

bool sphereInsidePlanes(vec4 s, vec3 planes[4]) {
    // Widened by a relative margin too: the planes pass through the eye, so rounding grows with distance.
    float slack = s.w + 1e-4 * length(s.xyz);
    for (int i = 0; i < 4; ++i)
        if (dot(planes[i], s.xyz) < -slack) return false;
    return s.w > 0.0;
}

// Whether the light's bounding sphere touches the cell (view space).
bool lightTouchesCell(GpuLight light, Cell cell) {
    vec4 s = cullingSphere(light);
    return sphereTouchesBox(s, cell.lo, cell.hi) && sphereInsidePlanes(s, cell.planes);
}

// Positive view depth of a depth-buffer value.
float linearDepth(float d) {
    vec4 q = frame.invProj * vec4(0.0, 0.0, d, 1.0);
    return -q.z / q.w;
}
#endif
