// SPDX-License-Identifier: MIT
#include "scene/ModelNodes.h"

#include "penumbra/hierarchy/Components.h"
#include "penumbra/render/RenderContext.h"
#include "scene/SceneComponents.h"

#include <algorithm>
#include <utility>

namespace penumbra {
namespace {

constexpr float kMaxEmissive = 16.0f;

// Triangles wound the other way: a mirroring world transform turns them back to counter-clockwise.
MeshData reversedWinding(const MeshData& mesh) {
    MeshData copy = mesh;
    for (size_t i = 0; i + 2 < copy.indices.size(); i += 3) std::swap(copy.indices[i + 1], copy.indices[i + 2]);
    return copy;
}

// Everything one build creates goes into `out` at once, so that a failure releases exactly it.
class ModelBuild {
public:
    ModelBuild(std::shared_ptr<const Model> model, const std::string& path, Entity parent, HierarchyContext& scene,
               RenderContext& render, LoadedScene& out)
        : mShared(std::move(model)), mModel(*mShared), mPath(path), mParent(parent), mScene(scene), mRender(render),
          mOut(out) {}

    Status run() {
        mTextures.resize(mModel.textures.size());
        mMaterials.resize(mModel.materials.size());
        for (bool mirrored : {false, true}) {
            mMeshes[size_t(mirrored)].resize(mModel.meshes.size());
            for (size_t m = 0; m < mModel.meshes.size(); ++m)
                mMeshes[size_t(mirrored)][m].resize(mModel.meshes[m].primitives.size());
        }
        mNodes.reserve(mModel.nodes.size());
        for (size_t i = 0; i < mModel.nodes.size(); ++i)
            if (Status s = node(i); !s) return s;
        return {};
    }

    std::vector<Entity> nodeEntities() const {
        std::vector<Entity> out;
        for (const NodeState& n : mNodes) out.push_back(n.entity);
        return out;
    }

private:
    struct NodeState {
        Entity entity;
        bool mirrored = false; // the world transform has a negative determinant
    };

    Error error(const std::string& what) const { return Error{"model '" + mPath + "': " + what}; }

    Result<Entity> entity(const std::string& name) {
        const Entity e = mScene.createEntity(name);
        if (!e) return error("too many entities");
        mOut.entities.push_back(e);
        return e;
    }

    Result<TextureHandle> texture(int index) {
        if (index < 0 || size_t(index) >= mTextures.size()) return TextureHandle{};
        TextureHandle& slot = mTextures[size_t(index)];
        if (slot) return slot;
        const ModelTexture& t = mModel.textures[size_t(index)];
        const std::string name = t.name.empty() ? "model.texture." + std::to_string(index) : t.name;
        auto handle = mRender.createTexture(t.image, t.srgb, name);
        if (!handle) return error("textures[" + std::to_string(index) + "]: " + handle.error().message);
        mOut.textures.push_back(*handle);
        slot = *handle;
        return slot;
    }

    Result<MaterialHandle> material(int index) {
        if (index >= int(mMaterials.size())) index = -1;
        MaterialHandle& slot = index >= 0 ? mMaterials[size_t(index)] : mDefaultMaterial;
        if (slot) return slot;
        const ModelMaterial& m = index >= 0 ? mModel.materials[size_t(index)] : mDefaultModelMaterial;
        MaterialDesc desc = modelMaterialDesc(m);
        if (desc.name.empty()) desc.name = index >= 0 ? "model.material." + std::to_string(index) : "model.default";
        const std::pair<int, TextureHandle*> maps[] = {{m.baseColorTexture, &desc.albedoTexture},
                                                        {m.normalTexture, &desc.normalTexture},
                                                        {m.metallicRoughnessTexture, &desc.metalRoughnessTexture},
                                                        {m.emissiveTexture, &desc.emissiveTexture},
                                                        {m.occlusionTexture, &desc.occlusionTexture}};
        for (const auto& [textureIndex, target] : maps) {
            auto t = texture(textureIndex);
            if (!t) return t.error();
            *target = *t;
        }
        auto handle = mRender.createMaterial(desc);
        if (!handle) return error(handle.error().message);
        mOut.materials.push_back(*handle);
        slot = *handle;
        return slot;
    }

    // The scene shader lights back-facing fragments with the negated normal, so flipping the cull
    // mode of a mirrored draw would light it from the inside: its mesh is rewound instead.
    Result<MeshHandle> mesh(size_t meshIndex, size_t primitive, bool mirrored) {
        MeshHandle& slot = mMeshes[size_t(mirrored)][meshIndex][primitive];
        if (slot) return slot;
        const ModelMesh& m = mModel.meshes[meshIndex];
        const std::string name = "model." + (m.name.empty() ? std::to_string(meshIndex) : m.name) + "." +
                                 std::to_string(primitive) + (mirrored ? ".mirrored" : "");
        const MeshData& data = m.primitives[primitive].mesh;
        auto handle = mirrored ? mRender.createMesh(reversedWinding(data), name) : mRender.createMesh(data, name);
        if (!handle) return error(handle.error().message);
        mOut.meshes.push_back(*handle);
        slot = *handle;
        return slot;
    }

    Status draw(Entity e, size_t meshIndex, size_t primitive, bool mirrored) {
        auto m = mesh(meshIndex, primitive, mirrored);
        if (!m) return m.error();
        auto mat = material(mModel.meshes[meshIndex].primitives[primitive].material);
        if (!mat) return mat.error();
        mScene.add(e, Render{.mesh = *m, .material = *mat});
        mScene.add(e, SceneModelPrimitive{.model = mShared, .mesh = uint32_t(meshIndex),
                                          .primitive = uint32_t(primitive), .mirrored = mirrored});
        SceneModelNode* node = mScene.get<SceneModelNode>(e);
        node->hasRender = true;
        node->mesh = *m;
        node->material = *mat;
        return {};
    }

    Status node(size_t index) {
        const ModelNode& n = mModel.nodes[index];
        const std::string name = n.name.empty() ? "node " + std::to_string(index) : n.name;
        auto e = entity(name);
        if (!e) return e.error();
        mScene.add(*e, Transform{.position = n.translation, .rotation = n.rotation, .scale = n.scale});
        mScene.add(*e, SceneModelNode{.node = uint32_t(index), .name = name, .position = n.translation,
                                      .rotation = n.rotation, .scale = n.scale});
        NodeState state{.entity = *e, .mirrored = n.scale.x * n.scale.y * n.scale.z < 0.0f};
        if (n.parent >= 0) {
            const NodeState& parent = mNodes[size_t(n.parent)];
            mScene.setParent(*e, parent.entity);
            state.mirrored = state.mirrored != parent.mirrored;
        } else if (mParent) {
            mScene.setParent(*e, mParent);
        }
        mNodes.push_back(state);
        if (n.mesh < 0) return {};

        const size_t meshIndex = size_t(n.mesh);
        std::vector<size_t> drawable;
        const std::vector<ModelPrimitive>& primitives = mModel.meshes[meshIndex].primitives;
        for (size_t p = 0; p < primitives.size(); ++p)
            if (!primitives[p].mesh.indices.empty()) drawable.push_back(p);
        if (drawable.size() == 1) return draw(*e, meshIndex, drawable[0], state.mirrored);
        for (size_t p : drawable) {
            const std::string childName = name + " primitive " + std::to_string(p);
            auto child = entity(childName);
            if (!child) return child.error();
            mScene.add(*child, Transform{});
            mScene.add(*child, SceneModelNode{.node = uint32_t(index), .primitive = int(p), .name = childName});
            mScene.setParent(*child, *e);
            if (Status s = draw(*child, meshIndex, p, state.mirrored); !s) return s;
        }
        return {};
    }

    std::shared_ptr<const Model> mShared;
    const Model& mModel;
    const std::string& mPath;
    Entity mParent;
    HierarchyContext& mScene;
    RenderContext& mRender;
    LoadedScene& mOut;
    const ModelMaterial mDefaultModelMaterial{.name = "model.default"}; // glTF's default material
    std::vector<TextureHandle> mTextures;   // by Model texture; null until a material uses it
    std::vector<MaterialHandle> mMaterials; // by Model material; null until a primitive uses it
    MaterialHandle mDefaultMaterial;
    std::vector<std::vector<MeshHandle>> mMeshes[2]; // [mirrored][mesh][primitive]
    std::vector<NodeState> mNodes;
};

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

// glTF's material as authored for PBR, and its metallic-roughness factors mapped onto Blinn-Phong
// (blinnPhongFromMetalRoughness; with a metal-roughness texture material.glsl does the same per
// pixel); emissiveFactor as the emitted colour. Textures are attached by the caller.
MaterialDesc modelMaterialDesc(const ModelMaterial& material) {
    MaterialDesc desc;
    desc.name = material.name;
    desc.baseColor = material.baseColorFactor;
    desc.metallic = std::clamp(material.metallicFactor, 0.0f, 1.0f);
    desc.roughness = std::clamp(material.roughnessFactor, 0.0f, 1.0f);
    desc.occlusionStrength = std::clamp(material.occlusionStrength, 0.0f, 1.0f);
    const BlinnPhongTerms terms = blinnPhongFromMetalRoughness(desc.metallic, desc.roughness);
    desc.shininess = terms.shininess;
    desc.specularStrength = terms.specularStrength;
    desc.emissiveColor = glm::clamp(material.emissiveFactor, glm::vec3(0.0f), glm::vec3(kMaxEmissive));
    desc.normalScale = material.normalScale;
    // Blend keeps depth writes: scene.frag writes alpha 1 and the sky is drawn after the draws,
    // so a blended surface without depth would be painted over wherever the sky is behind it.
    if (material.alphaMode == AlphaMode::Blend) desc.blend = BlendMode::Alpha;
    if (material.alphaMode == AlphaMode::Mask) {
        desc.blend = BlendMode::Mask;
        desc.alphaCutoff = material.alphaCutoff;
    }
    if (material.doubleSided) desc.cull = CullMode::None;
    return desc;
}

Status instantiateModelNodes(std::shared_ptr<const Model> model, const std::string& nameForErrors, Entity parent,
                             HierarchyContext& scene, RenderContext& render, LoadedScene& out,
                             std::vector<Entity>* nodes) {
    LoadedScene part;
    ModelBuild build(std::move(model), nameForErrors, parent, scene, render, part);
    if (Status s = build.run(); !s) {
        releaseScene(part, scene, render);
        return s;
    }
    if (nodes) *nodes = build.nodeEntities();
    append(out.entities, part.entities);
    append(out.meshes, part.meshes);
    append(out.materials, part.materials);
    append(out.textures, part.textures);
    return {};
}

} // namespace penumbra
