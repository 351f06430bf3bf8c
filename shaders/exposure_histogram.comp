#version 460
#extension GL_GOOGLE_include_directive : require
#include "interop.h"
#include "exposure_state.glsl"

// Each invocation bins a 4x4 block of samples (every push.size.z-th pixel in x and y) by its luminance's EV100 (log2(L 100 / 12.5), L in
// cd/m^2): runs of one bin are counted in a register and added to the workgroup's shared bins
// once per run (neighbouring pixels mostly share a bin, and shared atomics and barriers are what
// a CPU rasterizer pays for), then the workgroup's bins to the frame's. Non-finite pixels are not
// counted; black ones (and any below the range) land in bin 0, any above it in the last.
#define BLOCK 4
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0) uniform sampler2D hdrImage;
layout(set = 0, binding = 1, std430) buffer State { PENUMBRA_EXPOSURE_STATE_MEMBERS; } state;
layout(push_constant) uniform Push { ExposureHistogramPush push; };

shared uint localBins[PENUMBRA_EXPOSURE_BINS];

void main() {
    const uint local = gl_LocalInvocationIndex;
    for (uint i = local; i < PENUMBRA_EXPOSURE_BINS; i += 256) localBins[i] = 0;
    barrier();
    const int stride = max(push.size.z, 1);
    const ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * BLOCK * stride;
    uint runBin = 0, runCount = 0;
    for (int y = 0; y < BLOCK; ++y)
        for (int x = 0; x < BLOCK; ++x) {
            const ivec2 p = origin + ivec2(x, y) * stride;
            if (any(greaterThanEqual(p, push.size.xy))) continue;
            const vec3 c = texelFetch(hdrImage, p, 0).rgb;
            // Tested before max(): max(NaN, 0) may well be 0.
            if (any(isnan(c)) || any(isinf(c))) continue;
            const float l = dot(max(c, vec3(0.0)), vec3(0.2126, 0.7152, 0.0722)) * push.params.x;
            if (isinf(l)) continue;
            uint bin = 0;
            if (l > 0.0) bin = uint(clamp(int(floor((log2(l * 8.0) - push.params.y) * push.params.z)), 0, PENUMBRA_EXPOSURE_BINS - 1));
            if (bin != runBin && runCount > 0) {
                atomicAdd(localBins[runBin], runCount);
                runCount = 0;
            }
            runBin = bin;
            runCount++;
        }
    if (runCount > 0) atomicAdd(localBins[runBin], runCount);
    barrier();
    for (uint i = local; i < PENUMBRA_EXPOSURE_BINS; i += 256)
        if (localBins[i] > 0) atomicAdd(state.bins[i], localBins[i]);
}
