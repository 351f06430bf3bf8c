// SPDX-License-Identifier: MIT
#include "penumbra/render/LightingProfile.h"

#include "core/Paths.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace penumbra {

const char* lightPipelineName(LightPipeline p) {
    switch (p) {
    case LightPipeline::Auto: return "auto";
    case LightPipeline::Forward: return "forward";
    case LightPipeline::ForwardPlus: return "forwardplus";
    case LightPipeline::Deferred: return "deferred";
    case LightPipeline::Clustered: return "clustered";
    }
    return "?";
}

bool parseLightPipeline(const std::string& name, LightPipeline& out) {
    for (LightPipeline p : {LightPipeline::Forward, LightPipeline::ForwardPlus, LightPipeline::Deferred,
                            LightPipeline::Clustered})
        if (name == lightPipelineName(p)) {
            out = p;
            return true;
        }
    return false;
}

LightPipeline LightingProfile::choose(uint32_t lightCount) const {
    for (const Rule& r : rules)
        if (lightCount <= r.maxLights) return r.pipeline;
    return rules.empty() ? LightPipeline::Forward : rules.back().pipeline;
}

LightingProfile defaultLightingProfile() {
    LightingProfile p;
    p.rules = {{16, LightPipeline::Forward}, {UINT32_MAX, LightPipeline::Clustered}};
    p.source = "built-in default";
    return p;
}

Result<std::vector<LightingProfile>> parseLightingProfiles(const std::string& text, const std::string& where) {
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded()) return Error{where + ": not valid JSON"};
    if (!doc.is_object() || !doc.contains("profiles") || !doc["profiles"].is_array())
        return Error{where + ": expected an object with a \"profiles\" array"};
    if (doc.value("version", 0) != 1) return Error{where + ": unsupported version (expected 1)"};
    std::vector<LightingProfile> out;
    for (size_t i = 0; i < doc["profiles"].size(); ++i) {
        const nlohmann::json& p = doc["profiles"][i];
        const std::string at = where + ": /profiles/" + std::to_string(i);
        if (!p.is_object() || !p.contains("device") || !p["device"].is_string() || !p.contains("rules") ||
            !p["rules"].is_array() || p["rules"].empty())
            return Error{at + ": needs a \"device\" string and a non-empty \"rules\" array"};
        LightingProfile profile;
        profile.device = p["device"].get<std::string>();
        profile.source = where;
        for (size_t k = 0; k < p["rules"].size(); ++k) {
            const nlohmann::json& r = p["rules"][k];
            const std::string rat = at + "/rules/" + std::to_string(k);
            if (!r.is_object() || !r.contains("maxLights") || !r["maxLights"].is_number_unsigned() ||
                !r.contains("pipeline") || !r["pipeline"].is_string())
                return Error{rat + ": needs \"maxLights\" (a non-negative integer) and \"pipeline\" (a name)"};
            LightingProfile::Rule rule;
            const uint64_t maxLights = r["maxLights"].get<uint64_t>();
            rule.maxLights = maxLights > UINT32_MAX ? UINT32_MAX : uint32_t(maxLights);
            if (!parseLightPipeline(r["pipeline"].get<std::string>(), rule.pipeline))
                return Error{rat + "/pipeline: unknown pipeline '" + r["pipeline"].get<std::string>() +
                             "' (forward, forwardplus, deferred, clustered)"};
            if (!profile.rules.empty() && rule.maxLights <= profile.rules.back().maxLights)
                return Error{rat + "/maxLights: rules must be in increasing maxLights order"};
            profile.rules.push_back(rule);
        }
        out.push_back(std::move(profile));
    }
    return out;
}

Result<std::vector<LightingProfile>> loadLightingProfiles(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path + ": cannot open"};
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str().size() > (1u << 20)) return Error{path + ": larger than 1 MiB"};
    return parseLightingProfiles(s.str(), path);
}

std::vector<LightingProfile> loadInstalledLightingProfiles(Log& log) {
    const std::string path = resourceDir() + "/profiles/lighting.json";
    auto profiles = loadLightingProfiles(path);
    if (!profiles) {
        log.warn("render", "light pipeline profiles: " + profiles.error().message + "; using the built-in default");
        return {};
    }
    return *profiles;
}

std::string serializeLightingProfiles(const std::vector<LightingProfile>& profiles) {
    nlohmann::json doc{{"version", 1}, {"profiles", nlohmann::json::array()}};
    for (const LightingProfile& p : profiles) {
        nlohmann::json rules = nlohmann::json::array();
        for (const auto& r : p.rules) rules.push_back({{"maxLights", r.maxLights}, {"pipeline", lightPipelineName(r.pipeline)}});
        doc["profiles"].push_back({{"device", p.device}, {"rules", rules}});
    }
    return doc.dump(2) + "\n";
}

LightingProfile profileForDevice(const std::vector<LightingProfile>& profiles, const std::string& deviceName) {
    for (const LightingProfile& p : profiles)
        if (p.device != "default" && deviceName.find(p.device) != std::string::npos) return p;
    for (const LightingProfile& p : profiles)
        if (p.device == "default") return p;
    return defaultLightingProfile();
}

} // namespace penumbra
