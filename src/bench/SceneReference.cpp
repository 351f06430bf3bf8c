// SPDX-License-Identifier: MIT
#include "bench/SceneReference.h"

#include "penumbra/hierarchy/Components.h"
#include "scene/PrimitiveMesh.h"
#include "render/AtmosphereModel.h"
#include "scene/SceneComponents.h"

namespace penumbra {

ReferenceMaterial referenceMaterial(const MaterialDescription& m, const RenderSettings& settings) {
    const bool pbr = settings.material.model == int(ShadingModel::Pbr);
    return {.albedo = m.baseColor,
            .specular = m.specular,
            .shininess = m.shininess,
            .emissive = m.emissive,
            .model = pbr ? MaterialModel::MetallicRoughness : MaterialModel::BlinnPhong,
            .metallic = m.metallic,
            .roughness = m.roughness};
}

glm::vec3 sunColorAtGround(const SceneView& view, const RenderSettings& settings) {
    if (settings.sky.model != int(SkyModel::Physical)) return view.sunColor;
    const gpu::AtmosphereUniforms u = makeAtmosphereUniforms(settings.atmosphere, view.cameraPosition,
                                                             view.sunColor * view.sunLightIntensity,
                                                             settings.sun.angularDiameterDeg);
    return view.sunColor * sunTransmittance(u, view.sunDirection);
}

ReferenceMaterial referenceMaterial(const MaterialDesc& m, const RenderSettings& settings) {
    const bool pbr = settings.material.model == int(ShadingModel::Pbr);
    return {.albedo = glm::vec3(m.baseColor),
            .specular = m.specularStrength,
            .shininess = m.shininess,
            .emissive = m.emissive,
            .model = pbr ? MaterialModel::MetallicRoughness : MaterialModel::BlinnPhong,
            .metallic = m.metallic,
            .roughness = m.roughness};
}

Result<ReferenceScene> referenceSceneOf(HierarchyContext& scene, const SceneView& view,
                                        const RenderSettings& settings) {
    ReferenceScene out;
    Status failed; // success until an entity has no reference
    scene.each<Render, Transform>([&](Entity e, const Render& render, const Transform& transform) {
        if (!failed) return;
        const std::string who = "entity '" + std::string(scene.name(e)) + "': ";
        const ScenePrimitive* primitive = scene.get<ScenePrimitive>(e);
        const SceneMaterial* material = scene.get<SceneMaterial>(e);
        if (!primitive || !material) {
            failed = Error{who + "its mesh or material does not come from a scene file's primitive; the reference cannot trace it"};
            return;
        }
        const MaterialDescription& m = material->desc;
        if (!m.albedoTexture.empty() || m.blend != MaterialBlend::Opaque || m.opacity < 1.0f) {
            failed = Error{who + "textured, blended and masked materials have no reference"};
            return;
        }
        out.meshes.push_back({.mesh = buildPrimitiveMesh(primitive->desc),
                              .world = transform.world,
                              .material = referenceMaterial(m, settings),
                              .castShadows = render.castShadows});
    });
    if (!failed) return failed.error();
    out.sun = {.toSun = glm::normalize(view.sunDirection), .color = sunColorAtGround(view, settings),
               .intensity = view.sunIntensity};
    out.ambient = settings.sun.ambientColor * settings.sun.ambientIntensity;
    out.energyCompensation = settings.material.energyCompensation;
    for (const LocalLight& l : view.lights) {
        if (l.spot)
            out.spotLights.push_back({.position = l.position, .direction = l.direction, .color = l.radiance,
                                      .intensity = 1.0f, .range = l.range, .cosInner = l.cosInner, .cosOuter = l.cosOuter});
        else
            out.pointLights.push_back({.position = l.position, .color = l.radiance, .intensity = 1.0f, .range = l.range});
    }
    out.view = view.view;
    out.proj = view.proj;
    return out;
}

} // namespace penumbra
