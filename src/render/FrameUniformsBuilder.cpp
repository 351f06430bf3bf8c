// SPDX-License-Identifier: MIT
#include "render/FrameUniformsBuilder.h"

#include "render/CameraRelative.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

uint64_t shadowMapKey(const SceneView& view, const glm::mat4& lightViewProj, uint32_t resolution) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&h](const void* data, size_t size) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    mix(&lightViewProj, sizeof(lightViewProj));
    mix(&resolution, sizeof(resolution));
    for (const DrawItem& d : view.draws) {
        if (!d.castShadows) continue;
        mix(&d.mesh.bits, sizeof(d.mesh.bits));
        mix(&d.material.bits, sizeof(d.material.bits)); // a masked material cuts its shadow
        mix(&d.world, sizeof(d.world));
    }
    return h ? h : 1;
}

gpu::FrameUniforms makeFrameUniforms(const SceneView& view, const RenderSettings& s, const ShadowPass::LightFit& light,
                                     uint32_t shadowResolution, bool shadowsOn, VkExtent2D extent,
                                     const LightPlan& plan, uint32_t cellCapacity) {
    gpu::FrameUniforms u{};
    u.view = view.view;
    u.proj = view.proj;
    u.viewProj = view.proj * view.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.lightViewProj = light.viewProj;
    u.cameraPosition = glm::vec4(view.cameraPosition, float(view.time));
    u.sunDirection = glm::vec4(glm::normalize(view.sunDirection), view.sunIntensity);
    u.sunColor = glm::vec4(view.sunColor, 0.0f);
    u.ambientColor = glm::vec4(s.sun.ambientColor * s.sun.ambientIntensity, 0.0f);
    const float texelWorld = light.width / float(shadowResolution);
    const float texelDepth = texelWorld / light.depthRange;
    u.shadowParams = {shadowsOn ? 1.0f : 0.0f, float(std::clamp(s.shadow.pcfRadius, 0, 5)), 1.0f / float(shadowResolution),
                      s.shadow.normalOffset * texelWorld};
    u.shadowBias = {s.shadow.constantBias * texelDepth, s.shadow.slopeBias * texelDepth, 10.0f, 0.0f};
    // The sun's projection is orthographic: a caster a world distance d above its receiver
    // blurs its edge over a disc of radius d * tan(angularDiameter / 2), whatever the depths.
    const float tanHalfAngle = std::tan(glm::radians(std::clamp(s.sun.angularDiameterDeg, 0.0f, 20.0f)) * 0.5f);
    const float maxRadius = std::max(s.shadow.pcssMaxRadius, 0.0f);
    u.shadowSoft = {tanHalfAngle * light.depthRange / light.extent.x, tanHalfAngle * light.depthRange / light.extent.y,
                    std::clamp(s.shadow.pcssMinRadius, 0.0f, maxRadius), maxRadius};
    u.skyParams = {std::cos(glm::radians(s.sky.sunDiscDegrees)), s.sky.sunDiscScale, s.sky.glowStrength,
                   s.sky.glowExponent};
    // The sky darkens as the sun sinks, and a band of the sun's colour rises along the horizon on
    // its side; both vanish once the sun is higher than ~17 degrees. Everything the sun adds
    // fades as it crosses the horizon: its intensity arrives faded (SceneView::sunIntensity).
    // (skyRadiance in common.glsl)
    const glm::vec3 sun = glm::vec3(u.sunDirection);
    const float darkening = glm::mix(0.1f, 1.0f, glm::smoothstep(-0.1f, 0.45f, sun.y));
    const float dusk = 1.0f - glm::smoothstep(0.0f, 0.3f, sun.y);
    u.skyHorizon = {darkening, darkening, darkening, dusk};
    const glm::vec2 sunXz = glm::normalize(glm::vec2(sun.x, sun.z) + glm::vec2(1e-5f));
    u.skySun = {sunXz.x, sunXz.y, 0.0f, 0.0f};
    u.debug = {s.debugView, int(extent.width), int(extent.height), 0};
    u.invProj = glm::inverse(view.proj);
    {
        // In double: the steps are differences of nearby rays.
        const glm::dmat4 invProj = glm::inverse(glm::dmat4(view.proj));
        const glm::dmat3 toWorld = glm::dmat3(glm::inverse(glm::dmat4(view.view)));
        const glm::dvec2 size{double(extent.width), double(extent.height)};
        auto rayAt = [&](double x, double y) { // view depth 1 under window point (x, y)
            const glm::dvec4 q = invProj * glm::dvec4(x / size.x * 2.0 - 1.0, y / size.y * 2.0 - 1.0, 0.0, 1.0);
            const glm::dvec3 r = glm::dvec3(q) / q.w;
            return toWorld * (r / -r.z);
        };
        const glm::dvec3 r0 = rayAt(0.5, 0.5);
        u.pixelRay = glm::vec4(glm::vec3(r0), 0.0f);
        u.pixelRayDx = glm::vec4(glm::vec3(rayAt(1.5, 0.5) - r0), 0.0f);
        u.pixelRayDy = glm::vec4(glm::vec3(rayAt(0.5, 1.5) - r0), 0.0f);
    }
    u.lightInfo = {int(view.lights.size()), int(plan.cellsX), int(plan.cellsY), int(cellCapacity)};
    const float nearPlane = std::max(view.nearPlane, 1e-4f), farPlane = std::max(view.farPlane, nearPlane * 1.001f);
    // Slices cover the depths the scene's bounds occupy, not all of near..far: with a far plane
    // 10^4 times the near one most slices would lie where nothing is.
    float lo = farPlane, hi = nearPlane;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c{(i & 1) ? view.boundsMax.x : view.boundsMin.x, (i & 2) ? view.boundsMax.y : view.boundsMin.y,
                          (i & 4) ? view.boundsMax.z : view.boundsMin.z};
        const float depth = -(view.view * glm::vec4(c, 1.0f)).z;
        lo = std::min(lo, depth);
        hi = std::max(hi, depth);
    }
    lo = std::clamp(lo, nearPlane, farPlane);
    hi = std::clamp(hi, lo * 1.001f, farPlane);
    u.clusterInfo = {lo, hi, float(PENUMBRA_CLUSTERS_Z) / std::log(hi / lo), 0.0f};
    u.depthRange = {nearPlane, farPlane, 0.0f, 0.0f};
    u.gridInfo = {int(plan.cells), PENUMBRA_CLUSTERS_Z, 0, 0};
    return u;
}

void setCascadeUniforms(gpu::FrameUniforms& u, const CascadeSet& set, const ShadowSettings& s,
                        glm::vec3 cameraPosition, float nearPlane, uint32_t resolution) {
    const int count = std::clamp(set.count, 1, kMaxCascades);
    u.cascadeInfo = {float(count), std::clamp(s.cascadeBlend, 0.0f, 0.5f), nearPlane, 0.0f};
    if (count == 1) {
        u.cascadeViewProj[0] = u.lightViewProj;
        u.cascadeUv[0] = {0.5f, 0.5f, 0.5f, 0.5f};
        u.cascadeDepth[0] = {1.0f, 0.0f, u.shadowBias.x, u.shadowBias.y};
        u.cascadeTexel[0] = {u.shadowParams.w, 0.0f, 0.0f, 0.0f};
        u.cascadeSplits = glm::vec4(3.0e38f);
        return;
    }
    u.shadowParams.z = 1.0f / float(cascadeAtlasSize(resolution, count));
    for (int i = 0; i < kMaxCascades; ++i) {
        const ShadowCascade& c = set.cascades[size_t(std::min(i, count - 1))];
        u.cascadeViewProj[i] = translatedBy(glm::mat4(c.viewProj), cameraPosition);
        u.cascadeUv[i] = c.uv;
        const float texelDepth = float(c.texelWorld / c.depthRange);
        u.cascadeDepth[i] = {c.depth.x, c.depth.y, s.constantBias * texelDepth, s.slopeBias * texelDepth};
        u.cascadeTexel[i] = {s.normalOffset * float(c.texelWorld), float(c.texelWorld), 0.0f, 0.0f};
        u.cascadeSplits[i] = set.splits[size_t(std::min(i, count - 1)) + 1];
    }
}

gpu::WaterUniforms makeWaterUniforms(const WaterSettings& w) {
    gpu::WaterUniforms u{};
    int count = 0;
    const auto terms = gerstnerTerms(w, count);
    for (int i = 0; i < count; ++i) {
        const GerstnerTerm& t = terms[size_t(i)];
        u.waves[i] = {t.direction.x, t.direction.y, t.amplitude, t.wavenumber};
        u.phase[i] = {t.phaseRate, t.q, 0.0f, 0.0f};
    }
    u.count = {w.enabled ? count : 0, 0, 0, 0};
    u.deepColor = glm::vec4(w.deepColor, w.fresnelF0);
    u.shallowColor = glm::vec4(w.shallowColor, w.sunShininess);
    return u;
}


} // namespace penumbra
