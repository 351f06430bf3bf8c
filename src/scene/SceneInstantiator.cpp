// SPDX-License-Identifier: MIT
#include "scene/SceneInstantiator.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "assets/GltfLoader.h"
#include "scene/ModelNodes.h"
#include "scene/PrimitiveMesh.h"
#include "scene/SceneComponents.h"
#include "scene/SceneNames.h"

#include <map>
#include <memory>
#include <unordered_map>

namespace penumbra {
namespace {

std::string resolvePath(const std::string& baseDir, const std::string& path) {
    if (path.empty() || path.front() == '/' || baseDir.empty()) return path;
    return baseDir.back() == '/' ? baseDir + path : baseDir + "/" + path;
}

// Everything one instantiation creates goes into `out` (or mTextures) at once, so that a
// failure can release exactly it.
class Instantiation {
public:
    Instantiation(const SceneDescription& d, const std::string& baseDir, HierarchyContext& scene,
                  RenderContext& render, Log& log, LoadedScene& out)
        : mDesc(d), mBaseDir(baseDir), mScene(scene), mRender(render), mLog(log), mOut(out) {}

    Status run() {
        for (size_t i = 0; i < mDesc.materials.size(); ++i) {
            TextureHandle albedo;
            std::shared_ptr<const Image8> image;
            auto m = material(mDesc.materials[i], "/materials/" + std::to_string(i), albedo, &image);
            if (!m) return m.error();
            mMaterials.push_back(*m);
            mAlbedos.push_back(albedo);
            mAlbedoImages.push_back(std::move(image));
        }
        mCreated.reserve(mDesc.entities.size());
        for (size_t i = 0; i < mDesc.entities.size(); ++i) {
            if (Status s = entity(mDesc.entities[i], i); !s) return s;
        }
        addCameraAndSun(mScene, mOut);
        mOut.name = mDesc.name;
        mOut.quality = mDesc.quality;
        mOut.focus = mDesc.camera.focus;
        mOut.distance = mDesc.camera.distance;
        mOut.yawDeg = mDesc.camera.yawDeg;
        mOut.pitchDeg = mDesc.camera.pitchDeg;
        return {};
    }

    void rollback() {
        releaseScene(mOut, mScene, mRender);
        for (TextureHandle t : mTextures) mRender.destroy(t);
        mTextures.clear();
    }

    const std::vector<TextureHandle>& textures() const { return mTextures; }

private:
    Error error(const std::string& pointer, const std::string& what) const {
        return Error{"scene '" + mDesc.name + "': " + pointer + ": " + what};
    }

    struct LoadedTexture {
        TextureHandle handle;
        std::shared_ptr<const Image8> image; // the texels, for the CPU references
    };

    Result<LoadedTexture> texture(const std::string& path, const std::string& pointer) {
        const std::string resolved = resolvePath(mBaseDir, path);
        if (auto it = mTextureCache.find(resolved); it != mTextureCache.end()) return it->second;
        auto image = readImage8(resolved);
        if (!image) return error(pointer, image.error().message);
        auto t = mRender.createTexture(*image, /*srgb=*/true, resolved);
        if (!t) return error(pointer, t.error().message);
        mTextures.push_back(*t);
        const LoadedTexture loaded{*t, std::make_shared<const Image8>(std::move(*image))};
        mTextureCache.emplace(resolved, loaded);
        return loaded;
    }

    Result<MaterialHandle> material(const MaterialDescription& m, const std::string& pointer, TextureHandle& albedo,
                                    std::shared_ptr<const Image8>* image = nullptr) {
        if (!m.albedoTexture.empty()) {
            auto t = texture(m.albedoTexture, pointer + "/albedoTexture");
            if (!t) return t.error();
            albedo = t->handle;
            if (image) *image = t->image;
        }
        auto handle = mRender.createMaterial(gpuMaterialDesc(m, albedo));
        if (!handle) return error(pointer, handle.error().message);
        mOut.materials.push_back(*handle);
        return handle;
    }

    Result<MaterialHandle> defaultMaterial(const std::string& pointer) {
        if (!mDefaultMaterial) {
            TextureHandle none;
            auto m = material(MaterialDescription{.name = "default"}, pointer, none);
            if (!m) return m;
            mDefaultMaterial = *m;
        }
        return mDefaultMaterial;
    }

    Result<MeshHandle> mesh(const PrimitiveDescription& p, const std::string& pointer) {
        std::string key = primitiveKey(p);
        if (auto it = mMeshCache.find(key); it != mMeshCache.end()) return it->second;
        auto m = mRender.createMesh(buildPrimitiveMesh(p), std::string(kPrimitiveKindNames[size_t(p.kind)]));
        if (!m) return error(pointer, m.error().message);
        mOut.meshes.push_back(*m);
        mMeshCache.emplace(std::move(key), *m);
        return m;
    }

    Status entity(const EntityDescription& e, size_t index) {
        const std::string pointer = "/entities/" + std::to_string(index);
        if (e.parent >= int(index)) return error(pointer + "/parent", "the parent must come earlier in the list");
        if (e.material >= int(mMaterials.size())) return error(pointer + "/material", "no such material");
        const Entity entity = mScene.createEntity(e.name);
        if (!entity) return error(pointer, "too many entities");
        mOut.entities.push_back(entity);
        mCreated.push_back(entity);
        if (e.hasTransform)
            mScene.add(entity, Transform{.position = e.position, .rotation = entityRotation(e), .scale = e.scale});
        if (e.parent >= 0) mScene.setParent(entity, mCreated[size_t(e.parent)]);
        if (e.rotationDegrees && e.hasTransform)
            mScene.add(entity, SceneRotationDegrees{.degrees = *e.rotationDegrees, .rotation = entityRotation(e)});
        if (e.light) mScene.add(entity, lightComponent(*e.light));
        if (e.camera)
            mScene.add(entity, Camera{.verticalFovRad = e.camera->verticalFovRadians,
                                      .nearPlane = e.camera->nearPlane,
                                      .farPlane = e.camera->farPlane});
        if (e.primitive) {
            auto m = mesh(*e.primitive, pointer + "/primitive");
            if (!m) return m.error();
            auto mat = e.material >= 0 ? Result<MaterialHandle>(mMaterials[size_t(e.material)])
                                       : defaultMaterial(pointer + "/material");
            if (!mat) return mat.error();
            mScene.add(entity, Render{.mesh = *m, .material = *mat, .castShadows = e.castShadows});
            mScene.add(entity, ScenePrimitive{.desc = *e.primitive});
            // Entities on the implicit default material get none: they are saved with "material" -1.
            if (e.material >= 0)
                mScene.add(entity, SceneMaterial{.desc = mDesc.materials[size_t(e.material)],
                                                 .albedo = mAlbedos[size_t(e.material)],
                                                 .albedoImage = mAlbedoImages[size_t(e.material)]});
        }
        if (!e.model.empty()) return model(e, entity, pointer);
        return {};
    }

    static Light lightComponent(const LightDescription& l) {
        return Light{.type = LightType(int(l.type)), .color = l.color, .intensity = l.intensity, .range = l.range,
                     .innerConeRad = l.innerConeRadians, .outerConeRad = l.outerConeRadians};
    }

    // The model's nodes under `entity`, then the file's overrides on them.
    Status model(const EntityDescription& e, Entity entity, const std::string& pointer) {
        const std::string resolved = resolvePath(mBaseDir, e.model);
        const std::string where = pointer + " ('" + e.name + "')";
        std::shared_ptr<const Model>& cached = mModelCache[resolved];
        if (!cached) {
            auto loaded = loadGltf(resolved);
            if (!loaded) return error(where + "/model", loaded.error().message);
            for (const std::string& w : loaded->warnings) mLog.warn("scene", w);
            cached = std::make_shared<const Model>(std::move(*loaded));
        }
        mScene.add(entity, SceneModel{.path = e.model, .resolved = resolved});
        if (Status s = instantiateModelNodes(cached, e.model, entity, mScene, mRender, mOut); !s)
            return error(where + "/model", s.error().message);
        std::map<std::pair<uint32_t, int>, Entity> byNode;
        std::vector<Entity> stack{entity};
        while (!stack.empty()) {
            const Entity at = stack.back();
            stack.pop_back();
            if (const SceneModelNode* n = mScene.get<SceneModelNode>(at)) byNode.emplace(std::pair(n->node, n->primitive), at);
            for (Entity c : mScene.children(at))
                if (mScene.has<SceneModelNode>(c)) stack.push_back(c);
        }
        for (size_t i = 0; i < e.overrides.size(); ++i) {
            const ModelNodeOverride& o = e.overrides[i];
            const std::string at = where + "/overrides/" + std::to_string(i);
            const auto it = byNode.find({o.node, o.primitive});
            const SceneModelNode* node = it == byNode.end() ? nullptr : mScene.get<SceneModelNode>(it->second);
            if (!node || (!o.nodeName.empty() && node->name != o.nodeName)) {
                mLog.warn("scene", "scene '" + mDesc.name + "': " + at + ": model '" + e.model +
                                       "' changed since the scene was saved: it has no node " +
                                       std::to_string(o.node) + (o.primitive >= 0 ? " primitive " + std::to_string(o.primitive) : "") +
                                       " named '" + o.nodeName + "'; this override is skipped");
                continue;
            }
            if (Status s = applyOverride(o, it->second, at); !s) return s;
        }
        return {};
    }

    Status applyOverride(const ModelNodeOverride& o, Entity e, const std::string& pointer) {
        if (o.transform) {
            const glm::quat rotation = o.rotationDegrees ? glm::quat(glm::radians(*o.rotationDegrees))
                                                         : entityRotation(EntityDescription{.rotation = o.rotation});
            mScene.add(e, Transform{.position = o.position, .rotation = rotation, .scale = o.scale});
            if (o.rotationDegrees) mScene.add(e, SceneRotationDegrees{.degrees = *o.rotationDegrees, .rotation = rotation});
        }
        Render* r = mScene.get<Render>(e);
        if (o.material >= 0 && r) {
            if (o.material >= int(mMaterials.size())) return error(pointer + "/material", "no such material");
            r->material = mMaterials[size_t(o.material)];
            mScene.add(e, SceneMaterial{.desc = mDesc.materials[size_t(o.material)], .albedo = mAlbedos[size_t(o.material)],
                                        .albedoImage = mAlbedoImages[size_t(o.material)]});
        }
        if (o.castShadows && r) r->castShadows = *o.castShadows;
        if (o.visible && !*o.visible && r) {
            mScene.remove<Render>(e);
            mScene.remove<SceneMaterial>(e);
        }
        return {};
    }


    const SceneDescription& mDesc;
    const std::string& mBaseDir;
    HierarchyContext& mScene;
    RenderContext& mRender;
    Log& mLog;
    LoadedScene& mOut;
    std::vector<MaterialHandle> mMaterials;
    std::vector<TextureHandle> mAlbedos; // per entry of mMaterials
    std::vector<std::shared_ptr<const Image8>> mAlbedoImages; // their texels, per entry
    MaterialHandle mDefaultMaterial;
    std::vector<Entity> mCreated;
    std::vector<TextureHandle> mTextures;
    std::unordered_map<std::string, LoadedTexture> mTextureCache;
    std::unordered_map<std::string, MeshHandle> mMeshCache;
    std::unordered_map<std::string, std::shared_ptr<const Model>> mModelCache;
};

} // namespace

Result<LoadedScene> instantiateScene(const SceneDescription& description, const std::string& baseDir,
                                     HierarchyContext& scene, RenderContext& render, Log& log,
                                     std::vector<TextureHandle>& textures) {
    LoadedScene out;
    Instantiation build(description, baseDir, scene, render, log, out);
    if (Status s = build.run(); !s) {
        build.rollback();
        return s.error();
    }
    textures.insert(textures.end(), build.textures().begin(), build.textures().end());
    return out;
}

} // namespace penumbra
