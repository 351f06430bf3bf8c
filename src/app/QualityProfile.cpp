// SPDX-License-Identifier: MIT
#include "app/QualityProfile.h"

#include "core/Paths.h"
#include "scene/JsonDocument.h"
#include "scene/SafeFileIo.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace penumbra {
namespace {

constexpr const char* kFormat = "penumbra-quality-profile";
constexpr int kVersion = 1;
constexpr size_t kMaxBytes = 4u << 20;
constexpr size_t kMaxDepth = 16;



Error bad(const std::string& where, const std::string& pointer, const std::string& why) {
    return Error{where + ": " + pointer + ": " + why};
}

Result<QualityChoice> parseChoice(const Json& j, const std::string& where, const std::string& pointer) {
    if (!j.is_object()) return bad(where, pointer, "expected an object");
    QualityChoice c;
    const auto settings = j.find("settings");
    if (settings == j.end() || !settings->is_object()) return bad(where, pointer + "/settings", "expected an object");
    for (auto it = settings->begin(); it != settings->end(); ++it) {
        if (!it->is_string()) return bad(where, pointer + "/settings/" + it.key(), "expected a string");
        c.settings.emplace_back(it.key(), it->get<std::string>());
    }
    const std::pair<const char*, double*> numbers[] = {
        {"gpuMs", &c.gpuMs}, {"misclassification", &c.misclassification}, {"psnrDb", &c.psnrDb}};
    for (const auto& [key, out] : numbers) {
        const auto v = j.find(key);
        if (v == j.end()) continue;
        if (!v->is_number()) return bad(where, pointer + "/" + key, "expected a number");
        *out = v->get<double>();
    }
    return c;
}

Result<SceneQualityProfile> parseProfile(const Json& j, const std::string& where, const std::string& pointer) {
    if (!j.is_object()) return bad(where, pointer, "expected an object");
    SceneQualityProfile p;
    for (const auto& [key, out] : {std::pair<const char*, std::string*>{"device", &p.device}, {"scene", &p.scene},
                                   {"date", &p.date}}) {
        const auto v = j.find(key);
        if (v == j.end() || !v->is_string()) return bad(where, pointer + "/" + key, "expected a string");
        *out = v->get<std::string>();
    }
    for (const auto& [key, out] : {std::pair<const char*, uint32_t*>{"width", &p.width}, {"height", &p.height}}) {
        const auto v = j.find(key);
        if (v != j.end() && v->is_number_unsigned()) *out = v->get<uint32_t>();
    }
    const auto choices = j.find("choices");
    if (choices == j.end() || !choices->is_array()) return bad(where, pointer + "/choices", "expected an array");
    for (size_t i = 0; i < choices->size(); ++i) {
        auto c = parseChoice((*choices)[i], where, pointer + "/choices/" + std::to_string(i));
        if (!c) return c.error();
        p.choices.push_back(std::move(*c));
    }
    return p;
}

} // namespace

Result<std::vector<SceneQualityProfile>> parseQualityProfiles(const std::string& text, const std::string& where) {
    auto doc = parseJsonDocument(text, where, kMaxDepth);
    if (!doc) return doc.error();
    const Json& root = *doc;
    if (!root.is_object() || root.value("format", std::string()) != kFormat)
        return Error{where + ": not a quality profile (\"format\": \"" + kFormat + "\" expected)"};
    const auto version = root.find("version");
    if (version == root.end() || !version->is_number_integer() || version->get<int>() < 1)
        return bad(where, "/version", "expected a positive integer");
    if (version->get<int>() > kVersion)
        return Error{where + ": written by a newer Penumbra: version " + std::to_string(version->get<int>()) +
                     ", this build reads up to " + std::to_string(kVersion)};
    const auto profiles = root.find("profiles");
    if (profiles == root.end() || !profiles->is_array()) return bad(where, "/profiles", "expected an array");
    std::vector<SceneQualityProfile> out;
    for (size_t i = 0; i < profiles->size(); ++i) {
        auto p = parseProfile((*profiles)[i], where, "/profiles/" + std::to_string(i));
        if (!p) return p.error();
        out.push_back(std::move(*p));
    }
    return out;
}

std::string serializeQualityProfiles(const std::vector<SceneQualityProfile>& profiles) {
    Json list = Json::array();
    for (const SceneQualityProfile& p : profiles) {
        Json choices = Json::array();
        for (const QualityChoice& c : p.choices) {
            Json settings = Json::object();
            for (const auto& [k, v] : c.settings) settings[k] = v;
            choices.push_back(Json{{"settings", settings},
                                   {"gpuMs", c.gpuMs},
                                   {"misclassification", c.misclassification},
                                   {"psnrDb", c.psnrDb}});
        }
        list.push_back(Json{{"device", p.device}, {"scene", p.scene}, {"date", p.date}, {"width", p.width},
                            {"height", p.height}, {"choices", choices}});
    }
    return Json{{"format", kFormat}, {"version", kVersion}, {"profiles", list}}.dump(2) + "\n";
}

Result<std::vector<SceneQualityProfile>> loadQualityProfiles(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && !ec) return std::vector<SceneQualityProfile>{};
    auto text = readRegularFile(path, kMaxBytes);
    if (!text) return text.error();
    return parseQualityProfiles(*text, path);
}

Status saveQualityProfile(const std::string& path, const SceneQualityProfile& profile) {
    auto existing = loadQualityProfiles(path);
    if (!existing) return existing.error();
    std::vector<SceneQualityProfile> profiles;
    for (SceneQualityProfile& p : *existing)
        if (p.device != profile.device || p.scene != profile.scene) profiles.push_back(std::move(p));
    profiles.push_back(profile);
    return writeFileAtomic(path, serializeQualityProfiles(profiles), false);
}

std::string installedQualityProfilePath() { return resourceDir() + "/profiles/quality.json"; }

const SceneQualityProfile* findQualityProfile(const std::vector<SceneQualityProfile>& profiles,
                                              const std::string& deviceName, const std::string& scene) {
    for (const SceneQualityProfile& p : profiles)
        if (p.scene == scene && !p.device.empty() && deviceName.find(p.device) != std::string::npos) return &p;
    return nullptr;
}

bool meets(const QualityChoice& c, const QualityBudget& budget) {
    if (budget.maxShadowMisclassification >= 0.0f &&
        (c.misclassification < 0.0 || c.misclassification > budget.maxShadowMisclassification))
        return false;
    if (budget.minPsnrDb >= 0.0f && (c.psnrDb < 0.0 || c.psnrDb < budget.minPsnrDb)) return false;
    return true;
}

std::optional<QualityChoice> cheapestWithin(const SceneQualityProfile& profile, const QualityBudget& budget) {
    std::optional<QualityChoice> best;
    for (const QualityChoice& c : profile.choices)
        if (meets(c, budget) && (!best || c.gpuMs < best->gpuMs)) best = c;
    return best;
}

} // namespace penumbra
