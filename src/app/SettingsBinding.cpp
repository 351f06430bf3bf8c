// SPDX-License-Identifier: MIT
#include "app/SettingsBinding.h"

#include "penumbra/render/PhysicalCamera.h"

namespace penumbra {

void bindSettings(ParameterRegistry& r, RenderSettings& s, CameraSettings& c) {
    r.addFloat("sun.azimuth", &s.sun.azimuthDeg, -360.0f, 360.0f, "sun azimuth in degrees (0 = +Z, 90 = +X)");
    r.addFloat("sun.elevation", &s.sun.elevationDeg, -90.0f, 90.0f, "sun elevation above the horizon in degrees");
    r.addColor("sun.color", &s.sun.color, "sun colour (linear)");
    r.addFloat("sun.intensity", &s.sun.intensity, 0.0f, 100.0f,
               "sun radiance scale: what a white Lambertian surface facing the sun reflects, in 20000 cd/m2");
    r.addScaledFloat("sun.illuminance", &s.sun.intensity, illuminanceLux(1.0f), 0.0f, illuminanceLux(100.0f),
                     "sun illuminance in lux (sun.intensity in physical units; 100000 lx is a clear noon)");
    r.addColor("sun.ambientColor", &s.sun.ambientColor, "ambient (sky) colour");
    r.addFloat("sun.ambient", &s.sun.ambientIntensity, 0.0f, 10.0f, "ambient intensity");
    r.addFloat("sun.angularDiameter", &s.sun.angularDiameterDeg, 0.0f, 20.0f,
               "angular diameter of the sun's disc in degrees (the reference's penumbrae; 0: a point sun)");

    r.addEnum("material.model", &s.material.model, {"pbr", "blinnphong"},
              "reflection model: glTF metallic-roughness (GGX) or the seed's Blinn-Phong");
    r.addBool("material.energyCompensation", &s.material.energyCompensation,
              "keep the energy rough metals lose to single scattering (PBR)");

    r.addBool("shadow.enabled", &s.shadow.enabled, "sun shadows");
    r.addBool("shadow.cache", &s.shadow.cacheStatic, "skip re-rendering the shadow map while nothing it shows changed");
    r.addBool("shadow.casterCulling", &s.shadow.casterCulling,
              "leave out casters whose shadow cannot reach the view (same image)");
    r.addInt("shadow.resolution", &s.shadow.resolution, 256, 8192, "shadow map size in texels");
    r.addEnum("shadow.filter", &s.shadow.pcfRadius, {"hard", "pcf3x3", "pcf5x5", "pcf7x7", "poisson", "pcss"},
              "shadow filter (poisson: 16 rotated Poisson-disk taps over 2 texels; pcss: penumbrae as wide as the sun's "
              "disc casts them from the nearest casters)");
    r.addInt("shadow.pcssBlockerSamples", &s.shadow.pcssBlockerSamples, 1, 64,
             "pcss blocker search: depth gathers of 4 texels each");
    r.addInt("shadow.pcssFilterSamples", &s.shadow.pcssFilterSamples, 1, 64, "pcss filter: bilinear comparison taps");
    r.addFloat("shadow.pcssMinRadius", &s.shadow.pcssMinRadius, 0.0f, 8.0f,
               "pcss: least filter radius in texels (contact shadows)");
    r.addFloat("shadow.pcssMaxRadius", &s.shadow.pcssMaxRadius, 1.0f, 64.0f,
               "pcss: largest filter and blocker-search radius in texels (bounds the cost)");
    r.addFloat("shadow.constantBias", &s.shadow.constantBias, 0.0f, 20.0f, "constant depth bias in texels");
    r.addFloat("shadow.slopeBias", &s.shadow.slopeBias, 0.0f, 20.0f, "slope-scaled depth bias in texels");
    r.addFloat("shadow.normalOffset", &s.shadow.normalOffset, 0.0f, 20.0f, "normal offset in texels");
    r.addInt("shadow.cascades", &s.shadow.cascades, 1, 4,
             "sun shadow cascades (1: one map over the scene; 2..4: maps fitted to slices of the view, each "
             "shadow.resolution square)");
    r.addFloat("shadow.cascadeLambda", &s.shadow.cascadeLambda, 0.0f, 1.0f,
               "cascade split scheme: 0 uniform, 1 logarithmic, between a blend (practical split scheme)");
    r.addFloat("shadow.cascadeBlend", &s.shadow.cascadeBlend, 0.0f, 0.5f,
               "share of each cascade's depth range blended into the next (0: hard seams)");
    r.addBool("shadow.cascadeSnap", &s.shadow.cascadeSnap,
              "snap cascades to whole texels so a moving camera does not make shadow edges shimmer");
    r.addFloat("shadow.cascadeDistance", &s.shadow.cascadeDistance, 0.0f, 1.0e6f,
               "view depth the last cascade ends at (0: the farthest point of the scene)");

    r.addFloat("post.exposure", &s.post.exposureEv, -20.0f, 20.0f,
               "exposure in EV (manual); exposure compensation in EV (physical and auto)");
    r.addEnum("camera.exposureMode", &s.camera.mode, {"manual", "physical", "auto"},
              "manual: 2^post.exposure; physical: aperture, shutter time and ISO (EV100); auto: EV100 from the image's "
              "luminance histogram");
    r.addFloat("camera.aperture", &s.camera.aperture, 0.5f, 64.0f, "physical camera: f-number");
    r.addFloat("camera.shutterTime", &s.camera.shutterTime, 1e-5f, 60.0f, "physical camera: shutter time in seconds");
    r.addFloat("camera.iso", &s.camera.iso, 10.0f, 409600.0f, "physical camera: sensitivity (ISO)");
    r.addBool("exposure.auto", &s.exposure.enabled, "automatic exposure (the same as camera.exposureMode=auto)");
    r.addFloat("exposure.lowPercent", &s.exposure.lowPercent, 0.0f, 100.0f,
               "auto exposure: the darkest pixels left out, in percent");
    r.addFloat("exposure.highPercent", &s.exposure.highPercent, 0.0f, 100.0f,
               "auto exposure: pixels above this percentile left out");
    r.addFloat("exposure.minEv", &s.exposure.minEv, -20.0f, 30.0f, "auto exposure: least EV100");
    r.addFloat("exposure.maxEv", &s.exposure.maxEv, -20.0f, 30.0f, "auto exposure: largest EV100");
    r.addFloat("exposure.speedUp", &s.exposure.speedUp, 0.0f, 100.0f,
               "auto exposure: adaptation rate per second toward a brighter scene");
    r.addInt("exposure.histogramStride", &s.exposure.histogramStride, 1, 64,
             "auto exposure: the histogram reads every n-th pixel in x and y");
    r.addFloat("exposure.speedDown", &s.exposure.speedDown, 0.0f, 100.0f,
               "auto exposure: adaptation rate per second toward a darker scene");
    r.addEnum("tonemap.operator", &s.post.toneMapper, {"aces", "reinhard", "none", "hable", "neutral"},
              "tone-mapping operator (ACES Narkowicz fit, extended Reinhard, clamp, Hable/Uncharted 2, Khronos PBR Neutral)");
    r.addFloat("tonemap.whitePoint", &s.post.whitePoint, 0.1f, 100.0f, "white point of extended Reinhard and Hable");
    r.addFloat("post.hueShift", &s.post.hueShiftDeg, -180.0f, 180.0f, "HSV grading: hue rotation in degrees");
    r.addFloat("post.saturation", &s.post.saturation, 0.0f, 4.0f, "HSV grading: saturation scale");
    r.addFloat("post.value", &s.post.value, 0.0f, 4.0f, "HSV grading: value (brightness) scale");
    r.addBool("debug.nanView", &s.post.nanView, "mark NaN (magenta), Inf (cyan) and clipped (red) pixels");
    r.addEnum("debug.view", &s.debugView,
              {"none", "normals", "albedo", "depth", "shadow", "lightspace", "shadowmap", "lightcount", "diffuse",
               "specular", "fresnel", "distribution", "geometry", "ibl"},
              "debug view of the scene pass (lightcount: lights per tile or cluster as a heat map; diffuse .. geometry: "
              "one term of the sun's PBR reflection; ibl: the sky's light alone)");
    r.addEnum("render.pipeline", &s.lighting.pipeline, {"auto", "forward", "forwardplus", "deferred", "clustered"},
              "light pipeline for point and spot lights (auto: per light count from the device profile)");
    r.addEnum("render.deferredShading", &s.lighting.deferredShading, {"compute", "fragment"},
              "deferred lighting as a compute dispatch or a fullscreen fragment pass (same shading, same image)");
    r.addInt("lights.count", &s.lights.count, 0, 65536, "animated point and spot lights of the `lights` scene");
    r.addBool("lights.animate", &s.lights.animate, "move the lights of the `lights` scene");
    r.addBool("quality.auto", &s.qualityAuto,
              "cheapest shadow settings meeting the scene's accuracy budget, from this device's quality profile");

    r.addBool("sky.enabled", &s.sky.enabled, "draw the sky");
    r.addEnum("sky.model", &s.sky.model, {"physical", "gradient"},
              "physical: Hillaire 2020's atmosphere (sky, sun colour, aerial perspective); gradient: the seed's painted sky");
    r.addBool("ibl.enabled", &s.ibl.enabled, "light PBR surfaces with the sky (image-based) instead of a constant ambient");
    r.addInt("ibl.environmentSize", &s.ibl.environmentSize, 16, 1024, "the sky's cube map size");
    r.addInt("ibl.specularSize", &s.ibl.specularSize, 4, 1024, "the prefiltered (GGX) cube's size at roughness 0");
    r.addInt("ibl.irradianceSize", &s.ibl.irradianceSize, 1, 64, "the SH9 irradiance cube's size");
    r.addInt("ibl.samples", &s.ibl.samples, 1, 4096, "GGX samples per prefiltered texel");
    r.addBool("ibl.rebuildAtOnce", &s.ibl.rebuildAtOnce, "rebuild in one frame when the sky changes (else spread over frames)");
    r.addBool("ibl.alwaysUpdate", &s.ibl.alwaysUpdate, "rebuild the IBL every frame (to measure its cost)");
    AtmosphereSettings& a = s.atmosphere;
    r.addFloat("atmosphere.planetRadius", &a.planetRadiusKm, 1.0f, 1.0e5f, "planet radius in km");
    r.addFloat("atmosphere.height", &a.heightKm, 1.0f, 1000.0f, "atmosphere thickness in km");
    r.addColor("atmosphere.rayleighScattering", &a.rayleighScattering, "Rayleigh scattering at the ground, per Mm");
    r.addFloat("atmosphere.rayleighScaleHeight", &a.rayleighScaleHeightKm, 0.1f, 100.0f, "Rayleigh scale height in km");
    r.addFloat("atmosphere.mieScattering", &a.mieScattering, 0.0f, 1000.0f, "Mie scattering at the ground, per Mm");
    r.addFloat("atmosphere.mieAbsorption", &a.mieAbsorption, 0.0f, 1000.0f, "Mie absorption at the ground, per Mm");
    r.addFloat("atmosphere.mieScaleHeight", &a.mieScaleHeightKm, 0.01f, 100.0f, "Mie scale height in km");
    r.addFloat("atmosphere.mieAnisotropy", &a.mieAnisotropy, -0.99f, 0.99f, "Mie phase anisotropy g (Cornette-Shanks)");
    r.addColor("atmosphere.ozoneAbsorption", &a.ozoneAbsorption, "ozone absorption at the layer's peak, per Mm");
    r.addFloat("atmosphere.ozonePeak", &a.ozonePeakKm, 0.0f, 1000.0f, "altitude of the ozone layer's peak in km");
    r.addFloat("atmosphere.ozoneHalfWidth", &a.ozoneHalfWidthKm, 0.1f, 1000.0f, "half width of the ozone layer in km");
    r.addColor("atmosphere.groundAlbedo", &a.groundAlbedo, "the planet's ground reflectance (multiple scattering)");
    r.addFloat("atmosphere.metresPerUnit", &a.metresPerUnit, 1e-3f, 1e6f, "world units in metres");
    r.addInt("atmosphere.transmittanceWidth", &a.transmittanceWidth, 8, 1024, "transmittance LUT width");
    r.addInt("atmosphere.transmittanceHeight", &a.transmittanceHeight, 4, 1024, "transmittance LUT height");
    r.addInt("atmosphere.multiScatteringSize", &a.multiScatteringSize, 4, 256, "multiple-scattering LUT size");
    r.addInt("atmosphere.skyViewWidth", &a.skyViewWidth, 8, 1024, "sky-view LUT width");
    r.addInt("atmosphere.skyViewHeight", &a.skyViewHeight, 8, 1024, "sky-view LUT height");
    r.addInt("atmosphere.aerialSize", &a.aerialSize, 4, 128, "aerial-perspective froxels across the screen");
    r.addInt("atmosphere.aerialSlices", &a.aerialSlices, 4, 128, "aerial-perspective depth slices");
    r.addFloat("atmosphere.aerialRange", &a.aerialRangeKm, 0.1f, 1000.0f, "aerial-perspective depth range in km");
    r.addInt("atmosphere.transmittanceSteps", &a.transmittanceSteps, 4, 512, "ray-march steps per transmittance texel");
    r.addInt("atmosphere.skyViewSteps", &a.skyViewSteps, 4, 512, "ray-march steps per sky-view texel");
    r.addEnum("atmosphere.aerialPerspective", &a.aerialPerspective, {"auto", "on", "off"},
              "haze on surfaces (auto: when the scene reaches farther than 1 km)");
    r.addBool("atmosphere.fp16", &a.fp16, "store the LUTs in half floats (off: 32-bit floats)");
    r.addBool("atmosphere.alwaysUpdate", &a.alwaysUpdate, "recompute every LUT every frame (to measure their cost)");
    r.addBool("render.frustumCulling", &s.frustumCulling, "skip draws outside the camera's view (same image)");
    r.addBool("render.instancing", &s.instancing, "one instanced draw per mesh and material (same image)");
    r.addFloat("sky.sunDiscSize", &s.sky.sunDiscDegrees, 0.05f, 10.0f, "angular radius of the sun disc in degrees");
    r.addFloat("sky.sunDiscScale", &s.sky.sunDiscScale, 0.0f, 1000.0f, "sun disc brightness");
    r.addFloat("sky.glow", &s.sky.glowStrength, 0.0f, 100.0f, "glow around the sun");
    r.addFloat("sky.glowExponent", &s.sky.glowExponent, 1.0f, 4096.0f, "glow falloff exponent");

    r.addBool("water.enabled", &s.water.enabled, "animate the water surface (off: flat)");
    r.addInt("water.waves", &s.water.waveCount, 1, kMaxGerstnerWaves, "number of Gerstner waves summed");
    r.addFloat("water.steepness", &s.water.steepness, 0.0f, 4.0f, "global steepness scale of every wave");
    r.addBool("water.clamp", &s.water.clampSteepness, "clamp steepness so the surface never loops (sum Q w A <= 1)");
    r.addColor("water.deepColor", &s.water.deepColor, "body colour along long optical paths");
    r.addColor("water.shallowColor", &s.water.shallowColor, "body colour looking straight down");
    r.addFloat("water.fresnelF0", &s.water.fresnelF0, 0.0f, 1.0f, "reflectance at normal incidence");
    r.addFloat("water.sunShininess", &s.water.sunShininess, 1.0f, 4096.0f, "sun glint exponent");
    for (int i = 0; i < kTunedGerstnerWaves; ++i) {
        GerstnerWave& w = s.water.waves[size_t(i)];
        const std::string k = "water.wave" + std::to_string(i) + ".";
        r.addFloat(k + "amplitude", &w.amplitude, 0.0f, 10.0f, "wave amplitude in metres");
        r.addFloat(k + "wavelength", &w.wavelength, 0.05f, 500.0f, "wavelength in metres");
        r.addFloat(k + "direction", &w.directionDeg, -360.0f, 360.0f, "travel direction in degrees (0 = +X)");
        r.addFloat(k + "speed", &w.speed, 0.0f, 50.0f, "phase speed in metres per second");
        r.addFloat(k + "steepness", &w.steepness, 0.0f, 2.0f, "steepness Q before the global scale and the clamp");
    }

    r.addEnum("camera.mode", &c.mode, {"orbit", "fly"}, "camera controller");
    r.addFloat("camera.fov", &c.verticalFovDeg, 10.0f, 120.0f, "vertical field of view in degrees");
    r.addFloat("camera.speed", &c.moveSpeed, 0.1f, 100.0f, "fly speed in units per second");
    r.addBool("render.vsync", &s.vsync, "wait for vertical sync when presenting (applies at start-up)");
}

} // namespace penumbra
