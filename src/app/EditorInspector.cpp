// SPDX-License-Identifier: MIT
#include "app/EditorInspector.h"

#include "app/EditorCommands.h"
#include "penumbra/hierarchy/Components.h"
#include "scene/SceneComponents.h"
#include "scene/SceneEntityParser.h"

#include <imgui.h>

#include <glm/gtc/quaternion.hpp>

#include <cstdio>
#include <string>
#include <utility>

namespace penumbra {
namespace {

constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;
constexpr float kMaxSize = float(kMaxPrimitiveSize);

// Tracks a group of widgets that should apply their edit once, when it ends.
struct DeferredEdit {
    bool active = false;
    bool apply = false;
    void track(bool changed, bool immediate) {
        active = active || ImGui::IsItemActive();
        apply = apply || ImGui::IsItemDeactivatedAfterEdit() || (changed && immediate);
    }
};

bool dragUint(const char* label, uint32_t* v, uint32_t lo, uint32_t hi) {
    return ImGui::DragScalar(label, ImGuiDataType_U32, v, 0.2f, &lo, &hi, "%u", kClamp);
}

template <size_t N>
bool enumCombo(const char* label, int* value, const char* const (&names)[N]) {
    return ImGui::Combo(label, value, names, int(N));
}

void copyName(char (&buffer)[256], std::string_view name) {
    std::snprintf(buffer, sizeof buffer, "%.*s", int(name.size()), name.data());
}

} // namespace

void EditorInspector::draw(const EditorRect& rect, EditorCommands& commands) {
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
    ImGui::Begin("Inspector", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    const Entity e = commands.state().selected;
    if (!commands.scene().hierarchy.isAlive(e)) {
        ImGui::TextDisabled("Select an entity in the hierarchy.");
        ImGui::End();
        return;
    }
    if (e != mEntity) {
        mEntity = e;
        mNameActive = mMaterialNameActive = mPrimitiveActive = false;
    }
    // Per-entity widget IDs: an edit in progress never lands on the next selection.
    ImGui::PushID(int(e.bits));
    ImGui::PushItemWidth(-110.0f);
    header(commands, e);
    transformSection(commands, e);
    renderSection(commands, e);
    lightSection(commands, e);
    cameraSection(commands, e);
    if (commands.scene().hierarchy.has<Tick>(e)) ImGui::TextDisabled("animated by code (Tick)");
    ImGui::Separator();
    addComponentButton(commands, e);
    ImGui::PopItemWidth();
    ImGui::PopID();
    ImGui::End();
}

void EditorInspector::header(EditorCommands& commands, Entity e) {
    const HierarchyContext& h = commands.scene().hierarchy;
    if (!mNameActive) copyName(mName, h.name(e));
    ImGui::InputText("name", mName, sizeof mName);
    mNameActive = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) commands.rename(e, mName);
    const Entity parent = h.parent(e);
    const std::string parentName = parent ? std::string(h.name(parent)) : std::string("(root)");
    ImGui::TextDisabled("parent: %s", parentName.c_str());
    if (commands.sceneOwned(e)) ImGui::TextDisabled("made by the scene loader: not saved");
}

void EditorInspector::transformSection(EditorCommands& commands, Entity e) {
    HierarchyContext& h = commands.scene().hierarchy;
    const Transform* t = h.get<Transform>(e);
    if (!t) return;
    bool keep = true;
    if (ImGui::CollapsingHeader("Transform", commands.sceneOwned(e) ? nullptr : &keep,
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        glm::vec3 position = t->position;
        if (ImGui::DragFloat3("position", &position.x, 0.05f)) commands.setPosition(e, position);
        const SceneRotationDegrees* hint = h.get<SceneRotationDegrees>(e);
        // + 0.0f turns the -0 that eulerAngles() gives for some axes into 0.
        glm::vec3 degrees =
            hint && hint->rotation == t->rotation ? hint->degrees : glm::degrees(glm::eulerAngles(t->rotation)) + 0.0f;
        if (ImGui::DragFloat3("rotation", &degrees.x, 0.5f, 0.0f, 0.0f, "%.2f"))
            commands.setRotationDegrees(e, degrees);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Euler XYZ degrees: about X first, then Y, then Z (fixed axes)");
        glm::vec3 scale = h.get<Transform>(e)->scale;
        if (ImGui::DragFloat3("scale", &scale.x, 0.01f, 0.001f, kMaxSize, "%.3f", kClamp)) commands.setScale(e, scale);
        if (e == commands.scene().loaded.camera) ImGui::TextDisabled("set by the camera controller every frame");
        if (e == commands.scene().loaded.sun) ImGui::TextDisabled("rotation set from sun.azimuth/elevation");
    }
    if (!keep) commands.removeComponent(e, EditorComponent::Transform);
}

void EditorInspector::renderSection(EditorCommands& commands, Entity e) {
    HierarchyContext& h = commands.scene().hierarchy;
    if (!h.has<Render>(e)) return;
    bool keep = true;
    if (ImGui::CollapsingHeader("Render", &keep, ImGuiTreeNodeFlags_DefaultOpen)) {
        primitiveFields(commands, e);
        ImGui::Spacing();
        materialFields(commands, e);
        ImGui::Spacing();
        if (const Render* r = h.get<Render>(e)) {
            bool castShadows = r->castShadows;
            if (ImGui::Checkbox("castShadows", &castShadows)) commands.setCastShadows(e, castShadows);
        }
    }
    if (!keep) commands.removeComponent(e, EditorComponent::Render);
}

void EditorInspector::primitiveFields(EditorCommands& commands, Entity e) {
    const ScenePrimitive* primitive = commands.scene().hierarchy.get<ScenePrimitive>(e);
    if (const SceneModelNode* node = commands.scene().hierarchy.get<SceneModelNode>(e);
        node && !primitive && commands.modelNode(e)) {
        ImGui::TextDisabled("mesh from its model (node %u); saved as the model's", node->node);
        return;
    }
    if (!primitive) {
        ImGui::TextDisabled("mesh built in code: not saved");
        if (ImGui::Button("Replace by a cube")) (void)commands.setPrimitive(e, PrimitiveDescription{});
        return;
    }
    if (!mPrimitiveActive) mPrimitive = primitive->desc;
    PrimitiveDescription& p = mPrimitive;
    DeferredEdit edit;
    static const char* const kinds[] = {"cube", "sphere", "plane", "quad", "heightmap"};
    int kind = int(p.kind);
    const bool kindChanged = enumCombo("primitive", &kind, kinds);
    if (kindChanged) p.kind = PrimitiveKind(kind);
    edit.track(kindChanged, true);
    const auto size = [&](const char* label, float* v) {
        edit.track(ImGui::DragFloat(label, v, 0.01f, 0.001f, kMaxSize, "%.3f", kClamp), false);
    };
    const auto count = [&](const char* label, uint32_t* v, uint32_t lo, uint32_t hi) {
        edit.track(dragUint(label, v, lo, hi), false);
    };
    switch (p.kind) {
    case PrimitiveKind::Cube: size("size", &p.size); break;
    case PrimitiveKind::Sphere:
        size("radius", &p.radius);
        count("segments", &p.segments, 3, kMaxSphereSegments);
        count("rings", &p.rings, 2, kMaxSphereRings);
        break;
    case PrimitiveKind::Plane:
        size("size x", &p.sizeX);
        size("size z", &p.sizeZ);
        count("subdivisions", &p.subdivisions, 1, kMaxPlaneSubdivisions);
        break;
    case PrimitiveKind::Quad:
        size("size x", &p.sizeX);
        size("size y", &p.sizeY);
        break;
    case PrimitiveKind::Heightmap:
        count("cells x", &p.cellsX, 1, kMaxHeightmapCells);
        count("cells z", &p.cellsZ, 1, kMaxHeightmapCells);
        size("size x", &p.sizeX);
        size("size z", &p.sizeZ);
        edit.track(ImGui::DragFloat("height scale", &p.heightScale, 0.01f, -kMaxSize, kMaxSize, "%.3f", kClamp), false);
        ImGui::TextDisabled("height function: %s (%zu waves)", p.height.name.c_str(), p.height.waves.size());
        break;
    }
    mPrimitiveActive = edit.active;
    if (edit.apply) (void)commands.setPrimitive(e, mPrimitive);
}

void EditorInspector::materialFields(EditorCommands& commands, Entity e) {
    const SceneMaterial* current = commands.scene().hierarchy.get<SceneMaterial>(e);
    if (!current) {
        ImGui::TextDisabled("default material or one made in code");
        if (ImGui::Button("New material")) (void)commands.separateMaterial(e);
        return;
    }
    MaterialDescription m = current->desc;
    bool changed = false;
    if (!mMaterialNameActive) copyName(mMaterialName, m.name);
    ImGui::InputText("material", mMaterialName, sizeof mMaterialName);
    mMaterialNameActive = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        m.name = mMaterialName;
        changed = true;
    }
    changed |= ImGui::ColorEdit3("base colour", &m.baseColor.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::SliderFloat("opacity", &m.opacity, 0.0f, 1.0f, "%.3f", kClamp);
    ImGui::TextDisabled("physically based (material.model = pbr)");
    changed |= ImGui::SliderFloat("metallic", &m.metallic, 0.0f, 1.0f, "%.3f", kClamp);
    changed |= ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f, "%.3f", kClamp);
    changed |= ImGui::SliderFloat("occlusion", &m.occlusion, 0.0f, 1.0f, "%.3f", kClamp);
    ImGui::TextDisabled("Blinn-Phong (material.model = blinnphong)");
    changed |= ImGui::DragFloat("specular", &m.specular, 0.01f, 0.0f, 100.0f, "%.3f", kClamp);
    changed |=
        ImGui::SliderFloat("shininess", &m.shininess, 1.0f, 4096.0f, "%.1f", kClamp | ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::DragFloat("emissive", &m.emissive, 0.01f, 0.0f, 1.0e4f, "%.3f", kClamp);
    static const char* const culls[] = {"back", "none", "front"};
    static const char* const blends[] = {"opaque", "alpha", "mask"};
    int cull = int(m.cull), blend = int(m.blend);
    if (enumCombo("cull", &cull, culls)) {
        m.cull = MaterialCull(cull);
        changed = true;
    }
    if (enumCombo("blend", &blend, blends)) {
        m.blend = MaterialBlend(blend);
        changed = true;
    }
    if (m.blend == MaterialBlend::Mask)
        changed |= ImGui::SliderFloat("alpha cutoff", &m.alphaCutoff, 0.0f, 1.0f, "%.3f", kClamp);
    ImGui::TextDisabled("albedo texture: %s", m.albedoTexture.empty() ? "none" : m.albedoTexture.c_str());
    if (changed) (void)commands.setMaterial(e, m);
    if (const size_t users = commands.materialUsers(e); users > 1) {
        ImGui::TextDisabled("shared by %zu entities", users);
        ImGui::SameLine();
        if (ImGui::SmallButton("Make unique")) (void)commands.separateMaterial(e);
    }
}

void EditorInspector::lightSection(EditorCommands& commands, Entity e) {
    const Light* current = commands.scene().hierarchy.get<Light>(e);
    if (!current) return;
    Light edited = *current;
    Light* light = &edited;
    bool changed = false;
    bool keep = true;
    if (ImGui::CollapsingHeader("Light", commands.sceneOwned(e) ? nullptr : &keep, ImGuiTreeNodeFlags_DefaultOpen)) {
        static const char* const types[] = {"directional", "point", "spot"};
        int type = int(light->type);
        if (enumCombo("type", &type, types)) light->type = LightType(type), changed = true;
        changed |= ImGui::ColorEdit3("colour", &light->color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        changed |= ImGui::DragFloat("intensity", &light->intensity, 0.05f, 0.0f, 1.0e4f, "%.3f", kClamp);
        changed |= ImGui::DragFloat("range", &light->range, 0.1f, 0.0f, 1.0e6f, "%.2f", kClamp);
        float inner = glm::degrees(light->innerConeRad), outer = glm::degrees(light->outerConeRad);
        if (ImGui::DragFloat("inner cone", &inner, 0.2f, 0.0f, 90.0f, "%.1f deg", kClamp))
            light->innerConeRad = glm::radians(inner), changed = true;
        if (ImGui::DragFloat("outer cone", &outer, 0.2f, 0.0f, 90.0f, "%.1f deg", kClamp))
            light->outerConeRad = glm::radians(outer), changed = true;
        if (e == commands.scene().loaded.sun) ImGui::TextDisabled("colour and intensity follow the sun.* settings");
    }
    if (changed) commands.setLight(e, edited);
    if (!keep) commands.removeComponent(e, EditorComponent::Light);
}

void EditorInspector::cameraSection(EditorCommands& commands, Entity e) {
    const Camera* current = commands.scene().hierarchy.get<Camera>(e);
    if (!current) return;
    Camera edited = *current;
    Camera* camera = &edited;
    bool changed = false;
    bool keep = true;
    if (ImGui::CollapsingHeader("Camera", commands.sceneOwned(e) ? nullptr : &keep, ImGuiTreeNodeFlags_DefaultOpen)) {
        float fov = glm::degrees(camera->verticalFovRad);
        if (ImGui::DragFloat("vertical fov", &fov, 0.2f, 1.0f, 179.0f, "%.1f deg", kClamp))
            camera->verticalFovRad = glm::radians(fov), changed = true;
        changed |= ImGui::DragFloat("near", &camera->nearPlane, 0.001f, 1.0e-4f, camera->farPlane * 0.99f, "%.4f", kClamp);
        changed |= ImGui::DragFloat("far", &camera->farPlane, 1.0f, camera->nearPlane * 1.01f, 1.0e7f, "%.1f", kClamp);
        if (e == commands.scene().loaded.camera) ImGui::TextDisabled("the fov follows camera.fov");
    }
    if (changed) commands.setCamera(e, edited);
    if (!keep) commands.removeComponent(e, EditorComponent::Camera);
}

void EditorInspector::addComponentButton(EditorCommands& commands, Entity e) {
    const HierarchyContext& h = commands.scene().hierarchy;
    if (ImGui::Button("Add component")) ImGui::OpenPopup("add component");
    if (!ImGui::BeginPopup("add component")) return;
    const std::pair<const char*, EditorComponent> options[] = {{"Transform", EditorComponent::Transform},
                                                               {"Render (cube)", EditorComponent::Render},
                                                               {"Light (point)", EditorComponent::Light},
                                                               {"Camera", EditorComponent::Camera}};
    const bool present[] = {h.has<Transform>(e), h.has<Render>(e), h.has<Light>(e), h.has<Camera>(e)};
    for (size_t i = 0; i < 4; ++i) {
        ImGui::BeginDisabled(present[i]);
        if (ImGui::Selectable(options[i].first)) (void)commands.addComponent(e, options[i].second);
        ImGui::EndDisabled();
    }
    ImGui::EndPopup();
}

} // namespace penumbra
