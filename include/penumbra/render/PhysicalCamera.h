// SPDX-License-Identifier: MIT
#pragma once
// Physical units and the physical camera (Lagarde and de Rousiers 2014, "Moving Frostbite to
// PBR" §5; Filament's "Physically based camera").
//
// Units: the HDR target holds luminance in units of kNitsPerUnit cd/m^2, a fixed pre-exposure
// that keeps daylight inside half floats. A light's intensity I (sun.intensity) is the radiance a
// white Lambertian surface facing it reflects, so its illuminance is pi I kNitsPerUnit lux: the
// default sun (1.6) is 100 500 lx, a clear noon. The references (src/reference) and the physical
// sky use the same units, so none of them changes.
#include "penumbra/render/RenderSettings.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

inline constexpr float kNitsPerUnit = 20000.0f;
inline constexpr float kPi = 3.14159265358979f;

// Illuminance in lux of a light of intensity I, and back.
inline float illuminanceLux(float intensity) { return kPi * intensity * kNitsPerUnit; }
inline float intensityFromLux(float lux) { return lux / (kPi * kNitsPerUnit); }

// EV100 of aperture N (f-number), shutter time t (s) and sensitivity S (ISO): log2(N^2 / t * 100 / S).
// Inputs are clamped to positive values.
inline float ev100(float aperture, float shutterTime, float iso) {
    const float n = std::max(aperture, 1e-3f), t = std::max(shutterTime, 1e-9f), s = std::max(iso, 1e-3f);
    return std::log2(n * n / t * 100.0f / s);
}

// The EV100 that exposes an average luminance of `nits` cd/m^2 (reflected-light meter, K = 12.5).
inline float ev100FromLuminance(float nits) { return std::log2(std::max(nits, 1e-12f) * 100.0f / 12.5f); }

// Scale from luminance in cd/m^2 to the tone mapper's input for a camera at `ev`: the saturation-
// based sensitivity with a lens of 0.65 transmittance and vignetting, 1 / (1.2 * 2^EV100); the
// brightest luminance that does not saturate the sensor maps to 1.
inline float exposureFromEv100(float ev) { return 1.0f / (1.2f * std::exp2(ev)); }

inline ExposureMode exposureMode(const RenderSettings& s) {
    if (s.exposure.enabled) return ExposureMode::Auto;
    return ExposureMode(std::clamp(s.camera.mode, 0, 2));
}

// The camera's EV100 in physical mode.
inline float cameraEv100(const RenderSettings& s) { return ev100(s.camera.aperture, s.camera.shutterTime, s.camera.iso); }

// The multiplier the tone mapper's input gets from an HDR value (in kNitsPerUnit units) at
// EV100 `ev`, with post.exposure as compensation.
inline float exposureScaleAtEv100(float ev, float compensationEv) {
    return kNitsPerUnit * exposureFromEv100(ev) * std::exp2(compensationEv);
}

// The multiplier in manual (2^post.exposure) and physical mode; in auto mode the GPU finds the
// EV100 (AutoExposurePass) and this is the physical camera's value, used before the first frame.
inline float exposureScale(const RenderSettings& s) {
    if (exposureMode(s) == ExposureMode::Manual) return std::exp2(s.post.exposureEv);
    return exposureScaleAtEv100(cameraEv100(s), s.post.exposureEv);
}

} // namespace penumbra
