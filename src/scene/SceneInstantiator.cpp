// SPDX-License-Identifier: MIT
#include "scene/SceneInstantiator.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "scene/PrimitiveMesh.h"
#include "scene/SceneComponents.h"
#include "scene/SceneNames.h"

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
            auto m = material(mDesc.materials[i], "/materials/" + std::to_string(i), albedo);
            if (!m) return m.error();
            mMaterials.push_back(*m);
            mAlbedos.push_back(albedo);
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

    Result<TextureHandle> texture(const std::string& path, const std::string& pointer) {
        const std::string resolved = resolvePath(mBaseDir, path);
        if (auto it = mTextureCache.find(resolved); it != mTextureCache.end()) return it->second;
        auto t = mRender.loadTexture(resolved, /*srgb=*/true);
        if (!t) return error(pointer, t.error().message);
        mTextures.push_back(*t);
        mTextureCache.emplace(resolved, *t);
        return t;
    }

    Result<MaterialHandle> material(const MaterialDescription& m, const std::string& pointer, TextureHandle& albedo) {
        if (!m.albedoTexture.empty()) {
            auto t = texture(m.albedoTexture, pointer + "/albedoTexture");
            if (!t) return t.error();
            albedo = *t;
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
        mScene.add(entity, Transform{.position = e.position, .rotation = entityRotation(e), .scale = e.scale});
        if (e.parent >= 0) mScene.setParent(entity, mCreated[size_t(e.parent)]);
        if (e.rotationDegrees)
            mScene.add(entity, SceneRotationDegrees{.degrees = *e.rotationDegrees, .rotation = entityRotation(e)});
        if (!e.model.empty()) mScene.add(entity, SceneModel{.path = e.model});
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
                                                 .albedo = mAlbedos[size_t(e.material)]});
        } else if (!e.model.empty()) {
            mLog.warn("scene", "scene '" + mDesc.name + "': " + pointer + ": model '" + e.model +
                                   "' not loaded (glTF models are not supported here yet); the entity has no mesh");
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
    MaterialHandle mDefaultMaterial;
    std::vector<Entity> mCreated;
    std::vector<TextureHandle> mTextures;
    std::unordered_map<std::string, TextureHandle> mTextureCache;
    std::unordered_map<std::string, MeshHandle> mMeshCache;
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
