#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "interop.h"
#include "exposure_state.glsl"

// One workgroup, one invocation per bin: the mean EV100 of the pixels between two percentiles
// of this frame's histogram, clamped, and the adapted EV100 moved toward it exponentially
// (ev += (target - ev) (1 - exp(-rate dt)), within 1e-4 EV: there). The multiplier the tone
// mapper reads follows: cd/m^2 per unit * 2^compensation / (1.2 * 2^EV100). The bins are
// copied to lastBins and cleared for the next frame. A frame without a finite pixel changes
// nothing.
layout(local_size_x = PENUMBRA_EXPOSURE_BINS) in;
layout(set = 0, binding = 1, std430) buffer State { PENUMBRA_EXPOSURE_STATE_MEMBERS; } state;
layout(push_constant) uniform Push { ExposureAdaptPush push; };

shared uint counts[PENUMBRA_EXPOSURE_BINS];
shared uint partial[PENUMBRA_EXPOSURE_BINS];

void main() {
    const uint i = gl_LocalInvocationIndex;
    const uint c = state.bins[i];
    counts[i] = c;
    state.lastBins[i] = c;
    state.bins[i] = 0;
    // The total, a subgroup at a time.
    const uint sum = subgroupAdd(c);
    if (subgroupElect()) partial[gl_SubgroupID] = sum;
    barrier();
    if (i != 0) return;
    uint total = 0;
    for (uint s = 0; s < gl_NumSubgroups; ++s) total += partial[s];
    state.counts.x = total;
    const float binsPerEv = push.units.z, minEv = push.units.y;
    if (total == 0) {
        if (state.values.w == 0.0) {
            const float ev = push.fallback.x;
            state.values = vec4(ev, push.units.x * exp2(push.speed.w) / (1.2 * exp2(ev)), ev, 0.0);
        }
        return;
    }
    const float lo = push.window.x * float(total), hi = max(push.window.y * float(total), lo);
    float cumulative = 0.0, weighted = 0.0, weight = 0.0;
    int loBin = PENUMBRA_EXPOSURE_BINS - 1;
    for (int b = 0; b < PENUMBRA_EXPOSURE_BINS; ++b) {
        const float n = float(counts[b]);
        const float w = max(min(cumulative + n, hi) - max(cumulative, lo), 0.0);
        const float centre = minEv + (float(b) + 0.5) / binsPerEv;
        weighted += w * centre;
        weight += w;
        if (loBin == PENUMBRA_EXPOSURE_BINS - 1 && cumulative + n > lo) loBin = b;
        cumulative += n;
    }
    const float mean = weight > 0.0 ? weighted / weight : minEv + (float(loBin) + 0.5) / binsPerEv;
    const float target = clamp(mean, push.window.z, push.window.w);
    float ev = state.values.x;
    if (push.units.w != 0.0 || state.values.w == 0.0) {
        ev = target;
    } else {
        const float rate = target > ev ? push.speed.x : push.speed.y;
        ev += (target - ev) * (1.0 - exp(-rate * max(push.speed.z, 0.0)));
        if (abs(target - ev) < 1e-4) ev = target;
    }
    state.values = vec4(ev, push.units.x * exp2(push.speed.w) / (1.2 * exp2(ev)), target, 1.0);
}
