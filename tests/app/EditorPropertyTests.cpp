// SPDX-License-Identifier: MIT
// Property: any sequence of editor edits, saved and loaded again, gives back the scene it saved;
// undo walks back through every step and redo forward again. Seeded random sequences on small
// scenes; GPU resources on lavapipe (validation on), no frames drawn.
#include "app/EditorActions.h"
#include "app/EditorCommands.h"
#include "app/EditorHistory.h"
#include "app/EditorTestSupport.h"
#include "app/SceneLoader.h"
#include "app/SettingsBinding.h"
#include "penumbra/render/RenderContext.h"
#include "scene/SceneCapture.h"
#include "scene/SceneFile.h"
#include "scene/SceneTestSupport.h"
#include "support/HeadlessFixture.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace penumbra {
namespace {

const std::string kBox = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
const std::string kMorph =
    "/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";
constexpr int kSequences = 240;
constexpr int kActionsPerSequence = 14;

// A scene as the user sees it, independent of entity handles, load order and sibling order: a
// tree of entities, each with a key (names, kinds, flags and rounded numbers, for sorting) and
// its exact numbers (compared with a small tolerance: a quaternion is renormalised on load).
struct CaptureNode {
    std::string key;
    std::vector<float> numbers;
    std::vector<CaptureNode> children;
    std::string sortKey; // key and the children's sort keys
};

void addNumbers(CaptureNode& n, std::initializer_list<float> values) {
    for (float v : values) {
        n.numbers.push_back(v);
        char text[32];
        std::snprintf(text, sizeof text, " %.3f", double(v) + 0.0);
        n.key += text;
    }
}

void addMaterial(CaptureNode& n, const MaterialDescription& m) {
    n.key += " material '" + m.name + "' " + std::to_string(int(m.cull)) + std::to_string(int(m.blend)) + m.albedoTexture;
    addNumbers(n, {m.baseColor.x, m.baseColor.y, m.baseColor.z, m.opacity, m.metallic, m.roughness, m.occlusion,
                   m.specular, m.shininess, m.emissive, m.alphaCutoff});
}

CaptureNode captureEntity(const HierarchyContext& h, Entity e, const LoadedScene& loaded) {
    CaptureNode n;
    n.key = "'" + std::string(h.name(e)) + "'";
    if (const Transform* t = h.get<Transform>(e)) {
        glm::quat q = glm::normalize(t->rotation);
        if (q.w < 0.0f) q = -q; // q and -q are one rotation
        n.key += " T";
        addNumbers(n, {t->position.x, t->position.y, t->position.z, q.w, q.x, q.y, q.z, t->scale.x, t->scale.y,
                       t->scale.z});
    }
    if (const Render* r = h.get<Render>(e)) {
        n.key += r->castShadows ? " R+" : " R-";
        if (const ScenePrimitive* primitive = h.get<ScenePrimitive>(e)) {
            // Only the fields of its kind shape the mesh.
            const PrimitiveDescription& p = primitive->desc;
            n.key += " kind " + std::to_string(int(p.kind));
            switch (p.kind) {
            case PrimitiveKind::Cube: addNumbers(n, {p.size}); break;
            case PrimitiveKind::Sphere:
                n.key += " " + std::to_string(p.segments) + "x" + std::to_string(p.rings);
                addNumbers(n, {p.radius});
                break;
            case PrimitiveKind::Plane:
                n.key += " " + std::to_string(p.subdivisions);
                addNumbers(n, {p.sizeX, p.sizeZ});
                break;
            case PrimitiveKind::Quad: addNumbers(n, {p.sizeX, p.sizeY}); break;
            case PrimitiveKind::Heightmap: n.key += " heightmap"; break; // the edits make none
            }
        }
        if (const SceneMaterial* m = h.get<SceneMaterial>(e)) addMaterial(n, m->desc);
        else n.key += " built-in material";
        if (const SceneModelPrimitive* mp = h.get<SceneModelPrimitive>(e))
            n.key += " model mesh " + std::to_string(mp->mesh) + "." + std::to_string(mp->primitive);
    }
    if (const Light* l = h.get<Light>(e)) {
        n.key += " light " + std::to_string(int(l->type));
        addNumbers(n, {l->color.x, l->color.y, l->color.z, l->intensity, l->range, l->innerConeRad, l->outerConeRad});
    }
    if (const Camera* c = h.get<Camera>(e)) {
        n.key += " camera";
        addNumbers(n, {c->verticalFovRad, c->nearPlane, c->farPlane});
    }
    if (const SceneModel* m = h.get<SceneModel>(e)) n.key += " model " + m->resolved;
    if (const SceneModelNode* m = h.get<SceneModelNode>(e))
        n.key += " node " + std::to_string(m->node) + "/" + std::to_string(m->primitive);
    for (Entity c : h.children(e))
        if (c != loaded.camera && c != loaded.sun) n.children.push_back(captureEntity(h, c, loaded));
    std::sort(n.children.begin(), n.children.end(),
              [](const CaptureNode& a, const CaptureNode& b) { return a.sortKey < b.sortKey; });
    n.sortKey = n.key + "{";
    for (const CaptureNode& c : n.children) n.sortKey += c.sortKey + ",";
    n.sortKey += "}";
    return n;
}

CaptureNode captureScene(const HierarchyContext& h, const LoadedScene& loaded) {
    CaptureNode root{.key = "scene"};
    for (Entity e : h.roots())
        if (e != loaded.camera && e != loaded.sun) root.children.push_back(captureEntity(h, e, loaded));
    std::sort(root.children.begin(), root.children.end(),
              [](const CaptureNode& a, const CaptureNode& b) { return a.sortKey < b.sortKey; });
    return root;
}

// Empty when equal, else where they differ.
std::string difference(const CaptureNode& a, const CaptureNode& b, const std::string& path = "") {
    const std::string here = path + "/" + a.key.substr(0, a.key.find(' '));
    if (a.key != b.key) return here + ": '" + a.key + "' vs '" + b.key + "'";
    for (size_t i = 0; i < a.numbers.size(); ++i)
        if (!(std::abs(a.numbers[i] - b.numbers[i]) <= 1e-5f * std::max(1.0f, std::abs(a.numbers[i]))))
            return here + ": number " + std::to_string(i) + ": " + std::to_string(a.numbers[i]) + " vs " +
                   std::to_string(b.numbers[i]);
    if (a.children.size() != b.children.size())
        return here + ": " + std::to_string(a.children.size()) + " vs " + std::to_string(b.children.size()) + " children";
    for (size_t i = 0; i < a.children.size(); ++i)
        if (std::string d = difference(a.children[i], b.children[i], here); !d.empty()) return d;
    return {};
}

class EditorProperty : public HeadlessRenderTest {
protected:
    void SetUp() override {
        HeadlessRenderTest::SetUp();
        mLog.setEchoLevel(LogLevel::Error);
        bindSettings(mRegistry, mSettings, mCameraSettings);
        createRender(32, 32);
    }
    void TearDown() override {
        if (mRender) {
            mRender->waitIdle();
            releaseScene(mLoaded, mScene, *mRender);
        }
        HeadlessRenderTest::TearDown();
    }

    Status load(const std::string& path) {
        if (mRender) releaseScene(mLoaded, mScene, *mRender);
        mSettings = RenderSettings{};
        mCameraSettings = CameraSettings{};
        auto loaded = loadScene(path, mScene, *mRender, mRegistry, mLog, mSource);
        if (!loaded) return loaded.error();
        mLoaded = std::move(*loaded);
        mState = EditorState{};
        mHistory.clear();
        return {};
    }

    // Every entity the commands may pick: the loader's camera and sun and the model nodes only
    // where `nodes` asks for them.
    std::vector<Entity> candidates(bool nodes) const {
        std::vector<Entity> out;
        for (Entity e : mLoaded.entities)
            if (mScene.isAlive(e) && e != mLoaded.camera && e != mLoaded.sun && (nodes == mScene.has<SceneModelNode>(e)))
                out.push_back(e);
        return out;
    }

    // One random edit; returns what it did (for the failure message).
    std::string randomEdit(std::mt19937& rng, EditorCommands& c) {
        const auto pick = [&](const std::vector<Entity>& list) {
            return list.empty() ? Entity{} : list[std::uniform_int_distribution<size_t>(0, list.size() - 1)(rng)];
        };
        const auto real = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
        const auto vec = [&](float lo, float hi) { return glm::vec3(real(lo, hi), real(lo, hi), real(lo, hi)); };
        const Entity e = pick(candidates(false));
        const Entity node = pick(candidates(true));
        switch (std::uniform_int_distribution<int>(0, 16)(rng)) {
        case 0: (void)c.create(EditorShape(std::uniform_int_distribution<int>(0, 4)(rng)), pick(candidates(false))); return "create";
        case 1: c.destroy(e); return "delete";
        case 2: c.reparent(e, std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? Entity{} : pick(candidates(false))); return "reparent";
        case 3: c.setPosition(e, vec(-5.0f, 5.0f)); return "position";
        case 4: c.setRotationDegrees(e, vec(-180.0f, 180.0f)); return "rotation";
        case 5: c.setScale(e, vec(0.2f, 3.0f)); return "scale";
        case 6: {
            if (!mScene.has<SceneMaterial>(e)) (void)c.separateMaterial(e);
            const SceneMaterial* m = mScene.get<SceneMaterial>(e);
            if (!m) return "material (none)";
            MaterialDescription d = m->desc;
            d.baseColor = vec(0.0f, 1.0f);
            d.roughness = real(0.0f, 1.0f);
            d.metallic = real(0.0f, 1.0f);
            d.blend = MaterialBlend(std::uniform_int_distribution<int>(0, 2)(rng));
            (void)c.setMaterial(e, d);
            return "material";
        }
        case 7: {
            PrimitiveDescription p{.kind = PrimitiveKind(std::uniform_int_distribution<int>(0, 3)(rng))};
            p.size = real(0.5f, 2.0f);
            p.radius = real(0.2f, 1.0f);
            p.segments = 6 + rng() % 8;
            p.rings = 3 + rng() % 6;
            p.sizeX = real(0.5f, 3.0f);
            p.sizeY = real(0.5f, 3.0f);
            p.sizeZ = real(0.5f, 3.0f);
            (void)c.setPrimitive(e, p);
            return "primitive";
        }
        case 8: (void)c.addComponent(e, EditorComponent(std::uniform_int_distribution<int>(0, 3)(rng))); return "add component";
        case 9: c.removeComponent(e, EditorComponent(std::uniform_int_distribution<int>(0, 3)(rng))); return "remove component";
        case 10: {
            if (!mScene.has<Light>(e)) (void)c.addComponent(e, EditorComponent::Light);
            c.setLight(e, Light{.type = LightType(rng() % 3), .color = vec(0.0f, 2.0f), .intensity = real(0.0f, 50.0f),
                                .range = real(1.0f, 40.0f), .innerConeRad = real(0.0f, 0.6f), .outerConeRad = real(0.6f, 1.5f)});
            return "light";
        }
        case 11: {
            if (!mScene.has<Camera>(e)) (void)c.addComponent(e, EditorComponent::Camera);
            c.setCamera(e, Camera{.verticalFovRad = real(0.3f, 2.0f), .nearPlane = real(0.01f, 1.0f), .farPlane = real(10.0f, 900.0f)});
            return "camera";
        }
        case 12: c.rename(e, "entity " + std::to_string(rng() % 1000)); return "rename";
        case 13: (void)c.duplicate(e); return "duplicate";
        case 14: (void)c.addModel(rng() % 2 ? kBox : kMorph, pick(candidates(false))); return "add model";
        case 15: {
            if (!node) return "model node (none)";
            switch (rng() % 5) {
            case 0: c.setPosition(node, vec(-1.0f, 1.0f)); return "node position";
            case 1: c.removeComponent(node, EditorComponent::Render); return "node hide";
            case 2: (void)c.addComponent(node, EditorComponent::Render); return "node show";
            case 3: c.setCastShadows(node, rng() % 2 == 0); return "node shadows";
            default: {
                if (!mScene.has<SceneMaterial>(node)) (void)c.separateMaterial(node);
                const SceneMaterial* m = mScene.get<SceneMaterial>(node);
                if (!m) return "node material (no render)";
                MaterialDescription d = m->desc;
                d.baseColor = vec(0.0f, 1.0f);
                (void)c.setMaterial(node, d);
                return "node material";
            }
            }
        }
        default: {
            const char* keys[] = {"sun.elevation", "post.exposure", "tonemap.operator", "shadow.enabled"};
            const size_t k = rng() % 4;
            const std::string value = k == 0   ? std::to_string(int(rng() % 80))
                                      : k == 1 ? std::to_string(int(rng() % 5) - 2)
                                      : k == 2 ? std::string(rng() % 2 ? "hable" : "reinhard")
                                               : std::string(rng() % 2 ? "true" : "false");
            if (mRegistry.set(keys[k], value)) c.markDirty();
            return std::string("setting ") + keys[k];
        }
        }
    }

    ParameterRegistry mRegistry;
    RenderSettings mSettings;
    CameraSettings mCameraSettings;
    LoadedScene mLoaded;
    SceneSource mSource;
    EditorState mState;
    EditorHistory mHistory;
    TempDir mDir;
};

TEST_F(EditorProperty, RandomEditsSurviveSaveAndLoad) {
    const std::string base = mDir.path() + "/base.json";
    writeText(base, R"({"format": "penumbra-scene", "version": 3, "name": "base", "entities": [
        {"name": "Floor", "primitive": {"kind": "plane", "sizeX": 6, "sizeZ": 6}},
        {"name": "Box", "transform": {"position": [0, 1, 0]}, "primitive": {"kind": "cube"}},
        {"name": "Lamp", "parent": 1, "light": {"type": "point", "color": [1, 0.5, 0.2], "intensity": 5}}]})");
    const std::string path = mDir.path() + "/edited.json";
    for (int seed = 1; seed <= kSequences; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        ASSERT_TRUE(load(base).ok());
        std::mt19937 rng{uint32_t(seed)};
        EditorScene target{mScene, *mRender, mLoaded};
        EditorCommands commands(target, mState, mLog);
        std::string actions;
        for (int i = 0; i < kActionsPerSequence; ++i) {
            mScene.updateTransforms(0.0, 1.0 / 60.0);
            actions += randomEdit(rng, commands) + "; ";
        }
        const CaptureNode before = captureScene(mScene, mLoaded);
        EditorActions save(mLog, mRegistry);
        const auto settings = save.changedSettings();
        auto saved = save.save(path, target, mSource, CameraDescription{});
        ASSERT_TRUE(saved) << saved.error().message << "\nactions: " << actions;
        const std::string text = readText(path);
        ASSERT_TRUE(load(path).ok()) << "seed " << seed << ": " << actions << "\n" << text;
        const std::string diff = difference(before, captureScene(mScene, mLoaded));
        ASSERT_TRUE(diff.empty()) << "seed " << seed << ": " << diff << "\nactions: " << actions << "\n" << text;
        EXPECT_EQ(EditorActions(mLog, mRegistry).changedSettings(), settings) << "seed " << seed;
        // Loaded back and saved again, the file says the same.
        EditorScene again{mScene, *mRender, mLoaded};
        ASSERT_TRUE(EditorActions(mLog, mRegistry).save(path, again, mSource, CameraDescription{}));
        ASSERT_EQ(readText(path), text) << "seed " << seed << ": " << actions;
    }
}

TEST_F(EditorProperty, UndoWalksBackEveryStepAndRedoForward) {
    const std::string base = mDir.path() + "/base.json";
    writeText(base, R"({"format": "penumbra-scene", "version": 3, "name": "base", "entities": [
        {"name": "Floor", "primitive": {"kind": "plane", "sizeX": 6, "sizeZ": 6}},
        {"name": "Box", "transform": {"position": [0, 1, 0]}, "primitive": {"kind": "cube"}}]})");
    for (int seed = 1; seed <= 60; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        ASSERT_TRUE(load(base).ok());
        std::mt19937 rng{uint32_t(seed) * 7919u};
        EditorScene target{mScene, *mRender, mLoaded};
        EditorCommands commands(target, mState, mLog);
        mHistory.record(target, mState, mRegistry);
        EXPECT_FALSE(mState.dirty);
        std::vector<CaptureNode> states{captureScene(mScene, mLoaded)};
        std::string actions;
        for (int i = 0; i < 10; ++i) {
            mScene.updateTransforms(0.0, 1.0 / 60.0);
            actions += randomEdit(rng, commands) + "; ";
            const bool edited = mState.pendingEdit;
            mHistory.record(target, mState, mRegistry);
            if (edited) states.push_back(captureScene(mScene, mLoaded));
        }
        ASSERT_EQ(mHistory.steps(), states.size()) << actions;
        for (size_t i = states.size() - 1; i > 0; --i) {
            ASSERT_TRUE(mHistory.undo(target, mState, mRegistry));
            const std::string diff = difference(states[i - 1], captureScene(mScene, mLoaded));
            ASSERT_TRUE(diff.empty()) << "seed " << seed << " undo to step " << i - 1 << ": " << diff << "\n" << actions;
        }
        EXPECT_FALSE(mHistory.undo(target, mState, mRegistry));
        EXPECT_FALSE(mState.dirty) << "back at the state the file holds";
        for (size_t i = 1; i < states.size(); ++i) {
            ASSERT_TRUE(mHistory.redo(target, mState, mRegistry));
            const std::string diff = difference(states[i], captureScene(mScene, mLoaded));
            ASSERT_TRUE(diff.empty()) << "seed " << seed << " redo to step " << i << ": " << diff << "\n" << actions;
        }
        EXPECT_EQ(mState.dirty, states.size() > 1);
        if (seed == 1)
            std::printf("[history] %zu steps of %zu entities: %zu bytes, %.0f bytes per entity and step\n",
                        mHistory.steps(), mLoaded.entities.size(), mHistory.bytes(),
                        double(mHistory.bytes()) / double(mHistory.steps() * mLoaded.entities.size()));
    }
}

// A scene file whose model is missing, malformed or changed: a missing or malformed one refuses
// the file, naming it and the entity, and loads nothing; a changed one loads with its stale
// overrides skipped and a warning.
TEST_F(EditorProperty, BadOrChangedModelsLoseNothing) {
    ASSERT_TRUE(load(sceneFile("default")).ok());
    const size_t entities = mScene.entityCount();
    const size_t resources = mRender->liveResourceCount();
    const std::string path = mDir.path() + "/models.json";
    const auto scene = [](const std::string& model, const std::string& overrides) {
        return R"({"format": "penumbra-scene", "version": 3, "name": "m", "settings": {"post.exposure": 2},
                   "entities": [{"name": "Duck", "model": ")" + model + R"(", "overrides": [)" + overrides + "]}]}";
    };
    for (const std::string& model : {std::string("missing.gltf"),
                                     std::string("/usr/share/assimp/models/glTF2/IndexOutOfRange/IndexOutOfRange.gltf")}) {
        writeText(path, scene(model, ""));
        SceneSource source;
        auto failed = loadScene(path, mScene, *mRender, mRegistry, mLog, source);
        ASSERT_FALSE(failed.ok()) << model;
        EXPECT_EQ(failed.error().message.rfind(path + ": scene 'm': /entities/0 ('Duck')/model: ", 0), 0u)
            << failed.error().message;
        EXPECT_EQ(mScene.entityCount(), entities);
        EXPECT_EQ(mRender->liveResourceCount(), resources);
    }
    // BoxTextured's node 1 has another name than the override says (the model changed): skipped.
    writeText(path, scene(kBox, R"({"node": 1, "nodeName": "renamed since", "visible": false})"));
    const uint64_t warnings = mLog.count(LogLevel::Warning);
    ASSERT_TRUE(load(path).ok());
    EXPECT_EQ(mLog.count(LogLevel::Warning), warnings + 1);
    size_t drawn = 0;
    mScene.each<Render>([&](Entity, Render&) { ++drawn; });
    EXPECT_EQ(drawn, 1u) << "the box is drawn: the stale override did not hide it";
}

// A glTF opened as the scene itself is no `model` entry: its nodes are ordinary entities (edited
// freely, saved with their transforms, their meshes reported as lost).
TEST_F(EditorProperty, AGltfOpenedAsTheSceneSavesItsNodesAsEntities) {
    ASSERT_TRUE(load(kBox).ok());
    EditorScene target{mScene, *mRender, mLoaded};
    EditorCommands commands(target, mState, mLog);
    const Entity mesh = commands.find("node 1"); // BoxTextured: node 0 holds node 1, the mesh
    ASSERT_TRUE(mesh);
    EXPECT_FALSE(commands.modelNode(mesh));
    EXPECT_TRUE(commands.rename(mesh, "renamed"));
    const SceneDescription d = describeScene(mLoaded, mScene, CameraDescription{}, {});
    EXPECT_EQ(d.entities.size(), mLoaded.entities.size() - 2) << "all but the camera and the sun";
    EXPECT_EQ(d.warnings.size(), 1u) << "the one mesh cannot be written";
    for (const EntityDescription& e : d.entities) EXPECT_TRUE(e.model.empty() && e.overrides.empty());
}

} // namespace
} // namespace penumbra
