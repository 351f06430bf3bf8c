// SPDX-License-Identifier: MIT
#include "scene/SceneEntityParser.h"

#include "scene/SceneNames.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace penumbra {
namespace {

const NumberRange kSize = NumberRange::positive(kMaxPrimitiveSize);

// What an index into a list of `count` items may be.
std::string indexExpectation(const std::string& what, size_t count) {
    if (count == 0) return "expected -1 (there is no " + what.substr(what.find(' ') + 1) + " to refer to)";
    return "expected -1 or the index of " + what + " (0 to " + std::to_string(count - 1) + ")";
}

Status parseWaves(JsonObjectReader& height, HeightFunctionDescription& out, JsonDiagnostics& diag) {
    const Json* waves = height.take("waves");
    if (!waves) return height.missing("waves");
    if (!waves->is_array() || waves->size() > kMaxHeightWaves)
        return height.error("waves", "expected an array of at most " + std::to_string(kMaxHeightWaves) +
                                         " waves, got " + describeJson(*waves));
    for (size_t i = 0; i < waves->size(); ++i) {
        auto r = JsonObjectReader::open((*waves)[i], childPointer(height.pointerOf("waves"), i), diag);
        if (!r) return r.error();
        JsonObjectReader& w = *r;
        HeightWave wave;
        PENUMBRA_SCENE_CHECK(w.readFloat("amplitude", wave.amplitude, NumberRange::any()));
        PENUMBRA_SCENE_CHECK(w.readVec2("sin", wave.sinFrequency, NumberRange::any()));
        PENUMBRA_SCENE_CHECK(w.readVec2("cos", wave.cosFrequency, NumberRange::any()));
        w.finish();
        out.waves.push_back(wave);
    }
    return {};
}

Status parseHeightFunction(JsonObjectReader& primitive, HeightFunctionDescription& out, JsonDiagnostics& diag) {
    const Json* value = primitive.take("height");
    if (!value) return {};
    auto r = JsonObjectReader::open(*value, primitive.pointerOf("height"), diag);
    if (!r) return r.error();
    JsonObjectReader& height = *r;
    if (!height.take("function")) return height.missing("function");
    size_t function = 0;
    PENUMBRA_SCENE_CHECK(height.readChoice("function", kHeightFunctionNames, function));
    out.name = std::string(kHeightFunctionNames[function]);
    if (out.name == "waves") PENUMBRA_SCENE_CHECK(parseWaves(height, out, diag));
    height.finish();
    return {};
}

// `Out` has position, rotation, rotationDegrees and scale (EntityDescription, ModelNodeOverride).
template <class Out>
Status parseTransform(JsonObjectReader& entity, Out& out, JsonDiagnostics& diag, bool* present = nullptr) {
    const Json* value = entity.take("transform");
    if (!value) return {};
    if constexpr (requires { out.hasTransform; }) {
        if (value->is_null()) {
            out.hasTransform = false;
            return {};
        }
    }
    if (present) *present = true;
    auto r = JsonObjectReader::open(*value, entity.pointerOf("transform"), diag);
    if (!r) return r.error();
    JsonObjectReader& t = *r;
    PENUMBRA_SCENE_CHECK(t.readVec3("position", out.position, NumberRange::any()));
    if (t.take("rotation") && t.take("rotationDegrees"))
        return t.error("rotation", "give either \"rotation\" (quaternion w, x, y, z) or \"rotationDegrees\", not both");
    if (t.take("rotationDegrees")) {
        glm::vec3 degrees{0.0f};
        PENUMBRA_SCENE_CHECK(t.readVec3("rotationDegrees", degrees, NumberRange::any()));
        out.rotationDegrees = degrees;
    } else if (t.take("rotation")) {
        float q[4] = {1.0f, 0.0f, 0.0f, 0.0f};
        PENUMBRA_SCENE_CHECK(t.readFloats("rotation", q, 4, NumberRange::any()));
        out.rotation = glm::quat(q[0], q[1], q[2], q[3]);
        if (!(glm::length(out.rotation) > 1e-6f))
            return t.error("rotation", "expected a quaternion [w, x, y, z] of non-zero length");
    }
    const Json* scale = t.take("scale");
    if (scale && scale->is_number()) {
        float uniform = 1.0f;
        PENUMBRA_SCENE_CHECK(t.readFloat("scale", uniform, NumberRange::positive()));
        out.scale = glm::vec3(uniform);
    } else {
        PENUMBRA_SCENE_CHECK(t.readVec3("scale", out.scale, NumberRange::positive()));
    }
    t.finish();
    return {};
}

Status parseLight(JsonObjectReader& entity, std::optional<LightDescription>& out, JsonDiagnostics& diag) {
    const Json* value = entity.take("light");
    if (!value) return {};
    auto r = JsonObjectReader::open(*value, entity.pointerOf("light"), diag);
    if (!r) return r.error();
    JsonObjectReader& l = *r;
    LightDescription light;
    if (!l.take("type")) return l.missing("type");
    size_t type = 0;
    PENUMBRA_SCENE_CHECK(l.readChoice("type", kLightKindNames, type));
    light.type = static_cast<LightKind>(type);
    const NumberRange value01 = NumberRange::between(0.0, kMaxLightValue);
    PENUMBRA_SCENE_CHECK(l.readVec3("color", light.color, value01));
    PENUMBRA_SCENE_CHECK(l.readFloat("intensity", light.intensity, value01));
    PENUMBRA_SCENE_CHECK(l.readFloat("range", light.range, value01));
    const NumberRange cone = NumberRange::between(0.0, kMaxConeRadians);
    PENUMBRA_SCENE_CHECK(l.readFloat("innerConeRadians", light.innerConeRadians, cone));
    PENUMBRA_SCENE_CHECK(l.readFloat("outerConeRadians", light.outerConeRadians, cone));
    l.finish();
    out = light;
    return {};
}

Status parseCameraComponent(JsonObjectReader& entity, std::optional<CameraComponentDescription>& out,
                            JsonDiagnostics& diag) {
    const Json* value = entity.take("camera");
    if (!value) return {};
    auto r = JsonObjectReader::open(*value, entity.pointerOf("camera"), diag);
    if (!r) return r.error();
    JsonObjectReader& c = *r;
    CameraComponentDescription camera;
    PENUMBRA_SCENE_CHECK(c.readFloat("verticalFovRadians", camera.verticalFovRadians, NumberRange{0.0, 3.14159, true}));
    PENUMBRA_SCENE_CHECK(c.readFloat("near", camera.nearPlane, NumberRange::positive(1.0e6)));
    PENUMBRA_SCENE_CHECK(c.readFloat("far", camera.farPlane, NumberRange::positive(1.0e7)));
    if (!(camera.farPlane > camera.nearPlane)) return c.error("far", "expected a far plane beyond the near plane");
    c.finish();
    out = camera;
    return {};
}

Status parseOverrides(JsonObjectReader& entity, std::vector<ModelNodeOverride>& out, size_t materialCount,
                      JsonDiagnostics& diag) {
    const Json* list = entity.take("overrides");
    if (!list) return {};
    if (!list->is_array() || list->size() > kMaxModelOverrides)
        return entity.error("overrides", "expected an array of at most " + std::to_string(kMaxModelOverrides) +
                                             " node overrides, got " + describeJson(*list));
    for (size_t i = 0; i < list->size(); ++i) {
        auto r = JsonObjectReader::open((*list)[i], childPointer(entity.pointerOf("overrides"), i), diag);
        if (!r) return r.error();
        JsonObjectReader& o = *r;
        ModelNodeOverride item;
        if (!o.take("node")) return o.missing("node");
        PENUMBRA_SCENE_CHECK(o.readUint("node", item.node, 0, uint32_t(kMaxSceneEntities)));
        PENUMBRA_SCENE_CHECK(o.readInt("primitive", item.primitive, -1, 1 << 20));
        PENUMBRA_SCENE_CHECK(o.readString("nodeName", item.nodeName));
        PENUMBRA_SCENE_CHECK(parseTransform(o, item, diag, &item.transform));
        if (const Json* material = o.take("material")) {
            int64_t m = -1;
            if (!readInteger(*material, o.pointerOf("material"), -1, int64_t(materialCount) - 1, m, diag))
                return o.error("material", indexExpectation("a material", materialCount) + ", got " +
                                               describeJson(*material));
            item.material = int(m);
        }
        if (o.take("visible")) {
            bool visible = true;
            PENUMBRA_SCENE_CHECK(o.readBool("visible", visible));
            item.visible = visible;
        }
        if (o.take("castShadows")) {
            bool cast = true;
            PENUMBRA_SCENE_CHECK(o.readBool("castShadows", cast));
            item.castShadows = cast;
        }
        o.finish();
        out.push_back(std::move(item));
    }
    return {};
}

} // namespace

Result<PrimitiveDescription> parsePrimitive(const Json& value, const std::string& pointer, JsonDiagnostics& diag) {
    auto r = JsonObjectReader::open(value, pointer, diag);
    if (!r) return r.error();
    JsonObjectReader& p = *r;
    if (!p.take("kind")) return p.missing("kind");
    size_t kind = 0;
    PENUMBRA_SCENE_CHECK(p.readChoice("kind", kPrimitiveKindNames, kind));
    PrimitiveDescription out;
    out.kind = static_cast<PrimitiveKind>(kind);
    switch (out.kind) {
    case PrimitiveKind::Cube:
        PENUMBRA_SCENE_CHECK(p.readFloat("size", out.size, kSize));
        break;
    case PrimitiveKind::Sphere:
        PENUMBRA_SCENE_CHECK(p.readFloat("radius", out.radius, kSize));
        PENUMBRA_SCENE_CHECK(p.readUint("segments", out.segments, 3, kMaxSphereSegments));
        PENUMBRA_SCENE_CHECK(p.readUint("rings", out.rings, 2, kMaxSphereRings));
        break;
    case PrimitiveKind::Plane:
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeX", out.sizeX, kSize));
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeZ", out.sizeZ, kSize));
        PENUMBRA_SCENE_CHECK(p.readUint("subdivisions", out.subdivisions, 1, kMaxPlaneSubdivisions));
        break;
    case PrimitiveKind::Quad:
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeX", out.sizeX, kSize));
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeY", out.sizeY, kSize));
        break;
    case PrimitiveKind::Heightmap: {
        uint32_t cells[2] = {out.cellsX, out.cellsZ};
        PENUMBRA_SCENE_CHECK(p.readUints("cells", cells, 2, 1, kMaxHeightmapCells));
        out.cellsX = cells[0];
        out.cellsZ = cells[1];
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeX", out.sizeX, kSize));
        PENUMBRA_SCENE_CHECK(p.readFloat("sizeZ", out.sizeZ, kSize));
        PENUMBRA_SCENE_CHECK(p.readFloat("heightScale", out.heightScale, NumberRange::any()));
        PENUMBRA_SCENE_CHECK(parseHeightFunction(p, out.height, diag));
        break;
    }
    }
    p.finish();
    return out;
}

Result<EntityDescription> parseEntity(const Json& value, const std::string& pointer, size_t index,
                                      size_t materialCount, JsonDiagnostics& diag) {
    auto r = JsonObjectReader::open(value, pointer, diag);
    if (!r) return r.error();
    JsonObjectReader& e = *r;
    EntityDescription out;
    PENUMBRA_SCENE_CHECK(e.readString("name", out.name));
    if (const Json* parent = e.take("parent")) {
        int64_t p = -1;
        if (!readInteger(*parent, e.pointerOf("parent"), -1, int64_t(index) - 1, p, diag))
            return e.error("parent", indexExpectation("an earlier entity", index) + ", got " + describeJson(*parent));
        out.parent = int(p);
    }
    PENUMBRA_SCENE_CHECK(parseTransform(e, out, diag));
    if (const Json* primitive = e.take("primitive")) {
        auto p = parsePrimitive(*primitive, e.pointerOf("primitive"), diag);
        if (!p) return p.error();
        out.primitive = *p;
    }
    PENUMBRA_SCENE_CHECK(e.readString("model", out.model));
    if (const Json* material = e.take("material")) {
        int64_t m = -1;
        if (!readInteger(*material, e.pointerOf("material"), -1, int64_t(materialCount) - 1, m, diag))
            return e.error("material", indexExpectation("a material", materialCount) + ", got " + describeJson(*material));
        out.material = int(m);
    }
    PENUMBRA_SCENE_CHECK(e.readBool("castShadows", out.castShadows));
    PENUMBRA_SCENE_CHECK(parseLight(e, out.light, diag));
    PENUMBRA_SCENE_CHECK(parseCameraComponent(e, out.camera, diag));
    PENUMBRA_SCENE_CHECK(parseOverrides(e, out.overrides, materialCount, diag));
    if (!out.overrides.empty() && out.model.empty())
        return e.error("overrides", "node overrides need a \"model\" on the same entity");
    e.finish();
    return out;
}

} // namespace penumbra
