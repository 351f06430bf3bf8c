// SPDX-License-Identifier: MIT
#include "scene/SceneFile.h"

#include "scene/JsonDocument.h"
#include "scene/JsonObjectReader.h"
#include "scene/SceneNames.h"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <exception>

namespace penumbra {
namespace {

constexpr int kIndent = 2;

// Integral values are written without a fraction ("24", not "24.0"); others with the shortest
// text that reads back as the same float.
Json number(float f) {
    if (!std::isfinite(f)) return nullptr; // not representable in JSON; the reader refuses it
    if (f == std::trunc(f) && std::fabs(f) < 1.0e15f) return static_cast<int64_t>(f);
    std::array<char, 64> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), f);
    double shortest = 0.0;
    if (ec == std::errc{} && std::from_chars(buffer.data(), end, shortest).ec == std::errc{} &&
        static_cast<float>(shortest) == f)
        return shortest;
    return static_cast<double>(f);
}

Json numbers(const float* v, size_t count) {
    Json out = Json::array();
    for (size_t i = 0; i < count; ++i) out.push_back(number(v[i]));
    return out;
}
Json vec(glm::vec2 v) { return numbers(&v.x, 2); }
Json vec(glm::vec3 v) { return numbers(&v.x, 3); }

// A setting is written as a JSON number or boolean only when reading that back gives the same text.
Json settingValue(const std::string& text) {
    if (text == "true") return true;
    if (text == "false") return false;
    const char* first = text.data();
    const char* last = first + text.size();
    int64_t i = 0;
    if (auto [p, ec] = std::from_chars(first, last, i); ec == std::errc{} && p == last && std::to_string(i) == text)
        return i;
    double d = 0.0;
    if (auto [p, ec] = std::from_chars(first, last, d); ec == std::errc{} && p == last && std::isfinite(d) &&
                                                       formatNumber(d) == text)
        return d;
    return text;
}

Json primitiveJson(const PrimitiveDescription& p) {
    Json out = Json::object();
    out["kind"] = std::string(kPrimitiveKindNames[size_t(p.kind)]);
    switch (p.kind) {
    case PrimitiveKind::Cube: out["size"] = number(p.size); break;
    case PrimitiveKind::Sphere:
        out["radius"] = number(p.radius);
        out["segments"] = p.segments;
        out["rings"] = p.rings;
        break;
    case PrimitiveKind::Plane:
        out["sizeX"] = number(p.sizeX);
        out["sizeZ"] = number(p.sizeZ);
        out["subdivisions"] = p.subdivisions;
        break;
    case PrimitiveKind::Quad:
        out["sizeX"] = number(p.sizeX);
        out["sizeY"] = number(p.sizeY);
        break;
    case PrimitiveKind::Heightmap: {
        out["cells"] = Json::array({p.cellsX, p.cellsZ});
        out["sizeX"] = number(p.sizeX);
        out["sizeZ"] = number(p.sizeZ);
        out["heightScale"] = number(p.heightScale);
        Json height = Json::object();
        height["function"] = p.height.name;
        if (p.height.name == "waves") {
            Json waves = Json::array();
            for (const HeightWave& w : p.height.waves)
                waves.push_back(Json{{"amplitude", number(w.amplitude)}, {"sin", vec(w.sinFrequency)},
                                     {"cos", vec(w.cosFrequency)}});
            height["waves"] = std::move(waves);
        }
        out["height"] = std::move(height);
        break;
    }
    }
    return out;
}

Json materialJson(const MaterialDescription& m) {
    Json out = Json::object();
    out["name"] = m.name;
    out["baseColor"] = vec(m.baseColor);
    out["opacity"] = number(m.opacity);
    out["metallic"] = number(m.metallic);
    out["roughness"] = number(m.roughness);
    out["occlusion"] = number(m.occlusion);
    out["specular"] = number(m.specular);
    out["shininess"] = number(m.shininess);
    out["emissive"] = number(m.emissive);
    if (!m.albedoTexture.empty()) out["albedoTexture"] = m.albedoTexture;
    out["cull"] = std::string(kCullNames[size_t(m.cull)]);
    out["blend"] = std::string(kBlendNames[size_t(m.blend)]);
    if (m.blend == MaterialBlend::Mask) out["alphaCutoff"] = m.alphaCutoff;
    return out;
}

template <class T>
Json transformJson(const T& e) {
    Json transform = Json::object();
    transform["position"] = vec(e.position);
    if (e.rotationDegrees) {
        transform["rotationDegrees"] = vec(*e.rotationDegrees);
    } else {
        const float q[4] = {e.rotation.w, e.rotation.x, e.rotation.y, e.rotation.z};
        transform["rotation"] = numbers(q, 4);
    }
    transform["scale"] = vec(e.scale);
    return transform;
}

Json overrideJson(const ModelNodeOverride& o) {
    Json out = Json::object();
    out["node"] = o.node;
    if (o.primitive >= 0) out["primitive"] = o.primitive;
    if (!o.nodeName.empty()) out["nodeName"] = o.nodeName;
    if (o.transform) out["transform"] = transformJson(o);
    if (o.material >= 0) out["material"] = o.material;
    if (o.visible) out["visible"] = *o.visible;
    if (o.castShadows) out["castShadows"] = *o.castShadows;
    return out;
}

Json entityJson(const EntityDescription& e) {
    Json out = Json::object();
    out["name"] = e.name;
    if (e.parent >= 0) out["parent"] = e.parent;
    out["transform"] = e.hasTransform ? transformJson(e) : Json(nullptr);
    if (e.primitive) out["primitive"] = primitiveJson(*e.primitive);
    if (!e.model.empty()) out["model"] = e.model;
    if (e.material >= 0) out["material"] = e.material;
    if (!e.castShadows) out["castShadows"] = false;
    if (e.light) {
        const LightDescription& l = *e.light;
        out["light"] = Json{{"type", std::string(kLightKindNames[size_t(l.type)])},
                            {"color", vec(l.color)},
                            {"intensity", number(l.intensity)},
                            {"range", number(l.range)},
                            {"innerConeRadians", number(l.innerConeRadians)},
                            {"outerConeRadians", number(l.outerConeRadians)}};
    }
    if (e.camera)
        out["camera"] = Json{{"verticalFovRadians", number(e.camera->verticalFovRadians)},
                             {"near", number(e.camera->nearPlane)},
                             {"far", number(e.camera->farPlane)}};
    if (!e.model.empty() && !e.overrides.empty()) {
        Json overrides = Json::array();
        for (const ModelNodeOverride& o : e.overrides) overrides.push_back(overrideJson(o));
        out["overrides"] = std::move(overrides);
    }
    return out;
}

std::string scalarText(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

// Like dump(kIndent), but arrays of scalars stay on one line ("[0, 1, 0]").
void emit(std::string& out, const Json& v, int depth) {
    const std::string pad(size_t(depth + 1) * kIndent, ' ');
    const std::string closePad(size_t(depth) * kIndent, ' ');
    if (v.is_object()) {
        if (v.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        size_t i = 0;
        for (auto it = v.begin(); it != v.end(); ++it, ++i) {
            out += pad + scalarText(Json(it.key())) + ": ";
            emit(out, it.value(), depth + 1);
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += closePad + "}";
    } else if (v.is_array()) {
        bool flat = true;
        for (const Json& item : v) flat = flat && !item.is_structured();
        if (flat) {
            out += "[";
            for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + scalarText(v[i]);
            out += "]";
            return;
        }
        out += "[\n";
        for (size_t i = 0; i < v.size(); ++i) {
            out += pad;
            emit(out, v[i], depth + 1);
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += closePad + "]";
    } else {
        out += scalarText(v);
    }
}

} // namespace

std::string serializeScene(const SceneDescription& scene) {
    try {
        Json doc = Json::object();
        doc["format"] = std::string(kSceneFormatName);
        doc["version"] = kSceneFormatVersion;
        doc["name"] = scene.name;
        Json settings = Json::object();
        for (const auto& [key, text] : scene.settings) settings[key] = settingValue(text);
        doc["settings"] = std::move(settings);
        doc["camera"] = Json{{"focus", vec(scene.camera.focus)},
                             {"distance", number(scene.camera.distance)},
                             {"yawDegrees", number(scene.camera.yawDeg)},
                             {"pitchDegrees", number(scene.camera.pitchDeg)}};
        if (scene.quality) {
            Json quality = Json::object();
            if (scene.quality->maxShadowMisclassification >= 0.0f)
                quality["maxShadowMisclassification"] = number(scene.quality->maxShadowMisclassification);
            if (scene.quality->minPsnrDb >= 0.0f) quality["minPsnrDb"] = number(scene.quality->minPsnrDb);
            doc["quality"] = std::move(quality);
        }
        Json materials = Json::array();
        for (const MaterialDescription& m : scene.materials) materials.push_back(materialJson(m));
        doc["materials"] = std::move(materials);
        Json entities = Json::array();
        for (const EntityDescription& e : scene.entities) entities.push_back(entityJson(e));
        doc["entities"] = std::move(entities);
        std::string out;
        emit(out, doc, 0);
        out += "\n";
        return out;
    } catch (const std::exception&) {
        return {}; // out of memory
    }
}

} // namespace penumbra
