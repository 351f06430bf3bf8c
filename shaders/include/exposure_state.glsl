// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_EXPOSURE_STATE_GLSL
#define PENUMBRA_EXPOSURE_STATE_GLSL
// Automatic exposure's state, kept across frames (AutoExposureEffect.h has the C++ side).
#define PENUMBRA_EXPOSURE_STATE_MEMBERS                                                                  \
    vec4 values;  /* x = adapted EV100, y = exposure multiplier, z = last target EV100, w = 1 once set */ \
    uvec4 counts; /* x = pixels binned in the last frame (finite ones), y = pixels looked at */          \
    uint bins[PENUMBRA_EXPOSURE_BINS];    /* this frame's, accumulating; cleared by the adapt pass */  \
    uint lastBins[PENUMBRA_EXPOSURE_BINS] /* the last frame's */
#endif
