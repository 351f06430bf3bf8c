#version 460
#extension GL_GOOGLE_include_directive : require
#include "interop.h"
#include "exposure_state.glsl"

// One pixel per invocation: its luminance's EV100 (log2(L 100 / 12.5), L in cd/m^2) binned into
// shared memory, then the workgroup's bins added to the frame's. Non-finite pixels are not
// counted; black ones (and any below the range) land in bin 0, any above it in the last.
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0) uniform sampler2D hdrImage;
layout(set = 0, binding = 1, std430) buffer State { PENUMBRA_EXPOSURE_STATE_MEMBERS; } state;
layout(push_constant) uniform Push { ExposureHistogramPush push; };

shared uint localBins[PENUMBRA_EXPOSURE_BINS];

void main() {
    const uint local = gl_LocalInvocationIndex;
    for (uint i = local; i < PENUMBRA_EXPOSURE_BINS; i += 256) localBins[i] = 0;
    barrier();
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(p, push.size.xy))) {
        const vec3 c = texelFetch(hdrImage, p, 0).rgb;
        // Tested before max(): max(NaN, 0) may well be 0.
        const bool finite = !any(isnan(c)) && !any(isinf(c));
        const float l = dot(max(c, vec3(0.0)), vec3(0.2126, 0.7152, 0.0722)) * push.params.x;
        if (finite && !isinf(l)) {
            int bin = 0;
            if (l > 0.0) bin = clamp(int(floor((log2(l * 8.0) - push.params.y) * push.params.z)), 0, PENUMBRA_EXPOSURE_BINS - 1);
            atomicAdd(localBins[bin], 1u);
        }
    }
    barrier();
    for (uint i = local; i < PENUMBRA_EXPOSURE_BINS; i += 256)
        if (localBins[i] > 0) atomicAdd(state.bins[i], localBins[i]);
}
