// SPDX-License-Identifier: MIT
#include "scene/SceneFile.h"

#include "scene/JsonObjectReader.h"
#include "scene/SceneEntityParser.h"
#include "scene/SceneNames.h"

#include "penumbra/render/Material.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <exception>
#include <limits>
#include <new>

namespace penumbra {
namespace {

std::string numberText(const Json& v) {
    if (v.is_number_unsigned()) return std::to_string(v.get<uint64_t>());
    if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
    return formatNumber(v.get<double>());
}

// Setting values become the text ParameterRegistry::set() reads; an array of numbers
// becomes "a,b,c" (the colour form).
Status settingText(const Json& v, const std::string& pointer, const JsonDiagnostics& diag, std::string& out) {
    const auto finite = [](const Json& n) { return n.is_number() && std::isfinite(n.get<double>()); };
    if (v.is_string()) {
        out = v.get<std::string>();
    } else if (v.is_boolean()) {
        out = v.get<bool>() ? "true" : "false";
    } else if (finite(v)) {
        out = numberText(v);
    } else if (v.is_array() && !v.empty() && v.size() <= 4) {
        out.clear();
        for (const Json& item : v) {
            if (!finite(item)) return diag.error(pointer, "expected an array of finite numbers");
            if (!out.empty()) out += ',';
            out += numberText(item);
        }
    } else {
        return diag.error(pointer, "expected a string, number, boolean or array of up to 4 numbers, got " +
                                       describeJson(v));
    }
    return {};
}

Status parseSettings(JsonObjectReader& root, SceneDescription& out, JsonDiagnostics& diag) {
    const Json* settings = root.take("settings");
    if (!settings) return {};
    if (!settings->is_object()) return root.error("settings", "expected an object of \"key\": value, got " +
                                                                  describeJson(*settings));
    for (auto it = settings->begin(); it != settings->end(); ++it) {
        const std::string pointer = childPointer(root.pointerOf("settings"), it.key());
        if (it.key().empty()) return diag.error(pointer, "empty parameter key");
        std::string text;
        PENUMBRA_SCENE_CHECK(settingText(it.value(), pointer, diag, text));
        out.settings.emplace_back(it.key(), std::move(text));
    }
    return {};
}

Status parseCamera(JsonObjectReader& root, CameraDescription& out, JsonDiagnostics& diag) {
    const Json* camera = root.take("camera");
    if (!camera) return {};
    auto r = JsonObjectReader::open(*camera, root.pointerOf("camera"), diag);
    if (!r) return r.error();
    JsonObjectReader& c = *r;
    PENUMBRA_SCENE_CHECK(c.readVec3("focus", out.focus, NumberRange::any()));
    PENUMBRA_SCENE_CHECK(c.readFloat("distance", out.distance, NumberRange::positive(1.0e6)));
    PENUMBRA_SCENE_CHECK(c.readFloat("yawDegrees", out.yawDeg, NumberRange::between(-3600.0, 3600.0)));
    PENUMBRA_SCENE_CHECK(c.readFloat("pitchDegrees", out.pitchDeg, NumberRange::between(-90.0, 90.0)));
    c.finish();
    return {};
}

Status parseQuality(JsonObjectReader& root, std::optional<QualityBudget>& out, JsonDiagnostics& diag) {
    const Json* quality = root.take("quality");
    if (!quality) return {};
    auto r = JsonObjectReader::open(*quality, root.pointerOf("quality"), diag);
    if (!r) return r.error();
    JsonObjectReader& q = *r;
    QualityBudget budget;
    PENUMBRA_SCENE_CHECK(q.readFloat("maxShadowMisclassification", budget.maxShadowMisclassification,
                                     NumberRange::between(0.0, 1.0)));
    PENUMBRA_SCENE_CHECK(q.readFloat("minPsnrDb", budget.minPsnrDb, NumberRange::between(0.0, 200.0)));
    q.finish();
    out = budget;
    return {};
}

Result<MaterialDescription> parseMaterial(const Json& value, const std::string& pointer, int version,
                                          JsonDiagnostics& diag) {
    auto r = JsonObjectReader::open(value, pointer, diag);
    if (!r) return r.error();
    JsonObjectReader& m = *r;
    MaterialDescription out;
    PENUMBRA_SCENE_CHECK(m.readString("name", out.name));
    PENUMBRA_SCENE_CHECK(m.readVec3("baseColor", out.baseColor, NumberRange::between(0.0, 1.0e4)));
    PENUMBRA_SCENE_CHECK(m.readFloat("opacity", out.opacity, NumberRange::between(0.0, 1.0)));
    PENUMBRA_SCENE_CHECK(m.readFloat("specular", out.specular, NumberRange::between(0.0, 100.0)));
    PENUMBRA_SCENE_CHECK(m.readFloat("shininess", out.shininess, NumberRange::between(1.0, 4096.0)));
    // Version 1 knew Blinn-Phong only: its materials keep the highlight their shininess gave.
    if (version < 2) out.roughness = roughnessFromShininess(out.shininess);
    PENUMBRA_SCENE_CHECK(m.readFloat("metallic", out.metallic, NumberRange::between(0.0, 1.0)));
    PENUMBRA_SCENE_CHECK(m.readFloat("roughness", out.roughness, NumberRange::between(0.0, 1.0)));
    PENUMBRA_SCENE_CHECK(m.readFloat("occlusion", out.occlusion, NumberRange::between(0.0, 1.0)));
    PENUMBRA_SCENE_CHECK(m.readFloat("emissive", out.emissive, NumberRange::between(0.0, 1.0e4)));
    PENUMBRA_SCENE_CHECK(m.readString("albedoTexture", out.albedoTexture));
    size_t cull = size_t(out.cull), blend = size_t(out.blend);
    PENUMBRA_SCENE_CHECK(m.readChoice("cull", kCullNames, cull));
    PENUMBRA_SCENE_CHECK(m.readChoice("blend", kBlendNames, blend));
    out.cull = static_cast<MaterialCull>(cull);
    out.blend = static_cast<MaterialBlend>(blend);
    PENUMBRA_SCENE_CHECK(m.readFloat("alphaCutoff", out.alphaCutoff, NumberRange::between(0.0, 1.0)));
    m.finish();
    return out;
}

// The array member `key` of root, or null when absent; an error when it is not an array of at
// most `maxCount` items.
Result<const Json*> arrayMember(JsonObjectReader& root, std::string_view key, size_t maxCount) {
    const Json* v = root.take(key);
    if (v && (!v->is_array() || v->size() > maxCount))
        return root.error(key, "expected an array of at most " + std::to_string(maxCount) + " items, got " +
                                   (v->is_array() ? std::to_string(v->size()) + " items" : describeJson(*v)));
    return v;
}

Status parseVersion(JsonObjectReader& root, const JsonDiagnostics& diag, int& out) {
    const Json* format = root.take("format");
    if (!format) return root.error("format", "required key is missing (scene files start with \"format\": \"" +
                                                 std::string(kSceneFormatName) + "\")");
    if (!format->is_string() || format->get_ref<const std::string&>() != kSceneFormatName)
        return root.error("format", "expected \"" + std::string(kSceneFormatName) + "\", got " + describeJson(*format));
    const Json* version = root.take("version");
    if (!version) return root.missing("version");
    int64_t v = 0;
    PENUMBRA_SCENE_CHECK(readInteger(*version, root.pointerOf("version"), 1, std::numeric_limits<int32_t>::max(), v, diag));
    if (v > kSceneFormatVersion)
        return Error{diag.file + ": written by a newer Penumbra: version " + std::to_string(v) +
                     ", this build reads up to " + std::to_string(kSceneFormatVersion)};
    out = int(v);
    return {};
}

Result<SceneDescription> readScene(const Json& doc, JsonDiagnostics& diag) {
    auto r = JsonObjectReader::open(doc, "", diag);
    if (!r) return r.error();
    JsonObjectReader& root = *r;
    SceneDescription out;
    PENUMBRA_SCENE_CHECK(parseVersion(root, diag, out.version));
    PENUMBRA_SCENE_CHECK(root.readString("name", out.name));
    PENUMBRA_SCENE_CHECK(parseSettings(root, out, diag));
    PENUMBRA_SCENE_CHECK(parseCamera(root, out.camera, diag));
    PENUMBRA_SCENE_CHECK(parseQuality(root, out.quality, diag));

    auto materials = arrayMember(root, "materials", kMaxSceneMaterials);
    if (!materials) return materials.error();
    if (*materials) {
        for (size_t i = 0; i < (*materials)->size(); ++i) {
            auto m = parseMaterial((**materials)[i], childPointer(root.pointerOf("materials"), i), out.version, diag);
            if (!m) return m.error();
            out.materials.push_back(std::move(*m));
        }
    }
    auto entities = arrayMember(root, "entities", kMaxSceneEntities);
    if (!entities) return entities.error();
    if (*entities) {
        for (size_t i = 0; i < (*entities)->size(); ++i) {
            auto e = parseEntity((**entities)[i], childPointer(root.pointerOf("entities"), i), i,
                                 out.materials.size(), diag);
            if (!e) return e.error();
            out.entities.push_back(std::move(*e));
        }
    }
    root.finish();
    out.warnings = std::move(diag.warnings);
    return out;
}

} // namespace

Result<SceneDescription> parseScene(std::string_view json, const std::string& nameForErrors) {
    if (json.size() > kMaxSceneFileBytes)
        return Error{nameForErrors + ": " + std::to_string(json.size()) + " bytes, more than the " +
                     std::to_string(kMaxSceneFileBytes >> 20) + " MiB a scene file may have"};
    try {
        auto doc = parseJsonDocument(json, nameForErrors, kMaxSceneNestingDepth);
        if (!doc) return doc.error();
        JsonDiagnostics diag{nameForErrors, {}};
        return readScene(*doc, diag);
    } catch (const std::bad_alloc&) {
        return Error{nameForErrors + ": out of memory while reading the scene"};
    } catch (const std::exception& e) {
        return Error{nameForErrors + ": cannot read the scene: " + e.what()};
    }
}

} // namespace penumbra
