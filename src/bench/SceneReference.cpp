// SPDX-License-Identifier: MIT
#include "bench/SceneReference.h"

#include "app/ModelInstantiator.h"
#include "penumbra/hierarchy/Components.h"
#include "scene/PrimitiveMesh.h"
#include "render/AtmosphereModel.h"
#include "scene/SceneComponents.h"

#include <map>
#include <memory>
#include <utility>

namespace penumbra {
namespace {

ReferenceAlpha referenceAlpha(MaterialBlend blend) {
    return blend == MaterialBlend::Alpha  ? ReferenceAlpha::Blend
           : blend == MaterialBlend::Mask ? ReferenceAlpha::Mask
                                          : ReferenceAlpha::Opaque;
}

// The reference's view of the glTF primitives: every texture of a model made once, sharing the
// model's decoded image (no second decode, no copy).
class ModelReferences {
public:
    explicit ModelReferences(const RenderSettings& settings) : mSettings(settings) {}

    MeshData mesh(const SceneModelPrimitive& p) const {
        MeshData mesh = p.model->meshes[p.mesh].primitives[p.primitive].mesh;
        // As the instantiator: a mirrored draw's mesh is rewound, so its front faces stay front.
        if (p.mirrored)
            for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
        return mesh;
    }

    ReferenceMaterial material(const SceneModelPrimitive& p) {
        const Model& model = *p.model;
        const int index = model.meshes[p.mesh].primitives[p.primitive].material;
        const ModelMaterial fallback{.name = "model.default"};
        const ModelMaterial& m = index >= 0 && size_t(index) < model.materials.size() ? model.materials[size_t(index)] : fallback;
        const MaterialDesc desc = modelMaterialDesc(m); // the factors exactly as the GPU material gets them
        ReferenceMaterial out = referenceMaterial(desc, mSettings);
        out.opacity = desc.baseColor.a;
        out.alpha = desc.blend == BlendMode::Alpha  ? ReferenceAlpha::Blend
                    : desc.blend == BlendMode::Mask ? ReferenceAlpha::Mask
                                                    : ReferenceAlpha::Opaque;
        out.alphaCutoff = desc.alphaCutoff;
        out.emissiveColor = desc.emissiveColor;
        out.normalScale = desc.normalScale;
        out.baseColorTexture = texture(p.model, m.baseColorTexture);
        out.normalTexture = texture(p.model, m.normalTexture);
        out.metallicRoughnessTexture = texture(p.model, m.metallicRoughnessTexture);
        out.emissiveTexture = texture(p.model, m.emissiveTexture);
        return out;
    }

private:
    std::shared_ptr<const ReferenceTexture> texture(const std::shared_ptr<const Model>& model, int index) {
        if (index < 0 || size_t(index) >= model->textures.size()) return nullptr;
        std::shared_ptr<const ReferenceTexture>& slot = mTextures[{model.get(), index}];
        if (!slot) {
            const ModelTexture& t = model->textures[size_t(index)];
            if (t.image.width == 0 || t.image.height == 0) return nullptr;
            // Aliasing: the image lives as long as the model does.
            slot = std::make_shared<ReferenceTexture>(std::shared_ptr<const Image8>(model, &t.image), t.srgb);
        }
        return slot;
    }

    const RenderSettings& mSettings;
    std::map<std::pair<const Model*, int>, std::shared_ptr<const ReferenceTexture>> mTextures;
};

} // namespace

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
    ModelReferences models(settings);
    // Scene-file albedo textures, one reference texture per decoded image.
    std::map<const Image8*, std::shared_ptr<const ReferenceTexture>> albedoTextures;
    Status failed; // success until an entity has no reference
    scene.each<Render, Transform>([&](Entity e, const Render& render, const Transform& transform) {
        if (!failed) return;
        const std::string who = "entity '" + std::string(scene.name(e)) + "': ";
        if (const SceneModelPrimitive* part = scene.get<SceneModelPrimitive>(e); part && part->model) {
            out.meshes.push_back({.mesh = models.mesh(*part),
                                  .world = transform.world,
                                  .material = models.material(*part),
                                  .castShadows = render.castShadows});
            return;
        }
        if (const SceneBuiltPrimitive* built = scene.get<SceneBuiltPrimitive>(e); built && built->mesh && built->material) {
            ReferenceMaterial traced = referenceMaterial(*built->material, settings);
            traced.opacity = built->material->baseColor.a;
            out.meshes.push_back({.mesh = *built->mesh, .world = transform.world, .material = traced,
                                  .castShadows = render.castShadows});
            return;
        }
        const ScenePrimitive* primitive = scene.get<ScenePrimitive>(e);
        const SceneMaterial* material = scene.get<SceneMaterial>(e);
        if (!primitive || !material) {
            failed = Error{who + "its mesh or material comes neither from a scene file's primitive nor from a glTF "
                                 "model; the reference cannot trace it"};
            return;
        }
        const MaterialDescription& m = material->desc;
        if (!m.albedoTexture.empty() && !material->albedoImage) {
            failed = Error{who + "its albedo texture's texels are not kept on the CPU (a material made in the editor "
                                 "after loading); the reference cannot trace it"};
            return;
        }
        ReferenceMaterial traced = referenceMaterial(m, settings);
        if (material->albedoImage) {
            std::shared_ptr<const ReferenceTexture>& t = albedoTextures[material->albedoImage.get()];
            if (!t) t = std::make_shared<const ReferenceTexture>(material->albedoImage, /*srgb=*/true);
            traced.baseColorTexture = t;
        }
        traced.opacity = m.opacity;
        traced.alpha = referenceAlpha(m.blend);
        traced.alphaCutoff = m.alphaCutoff;
        out.meshes.push_back({.mesh = buildPrimitiveMesh(primitive->desc),
                              .world = transform.world,
                              .material = traced,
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
