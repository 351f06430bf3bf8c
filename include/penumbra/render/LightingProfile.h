// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"
#include "penumbra/render/RenderSettings.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

// Which light pipeline `render.pipeline=auto` picks on one kind of device: the first rule whose
// maxLights is at least the scene's light count (the last rule covers any count). Written by
// `penumbra --bench lights` from measured crossovers; see docs/performance.md.
struct LightingProfile {
    struct Rule {
        uint32_t maxLights = 0;
        LightPipeline pipeline = LightPipeline::Forward;
    };
    std::string device = "default"; // substring of the Vulkan device name; "default" matches any
    std::vector<Rule> rules;
    std::string source;             // where it was read from, for messages

    LightPipeline choose(uint32_t lightCount) const;
};

// Used when no profile matches: forward for a few lights, clustered beyond.
LightingProfile defaultLightingProfile();
// Parses {"version": 1, "profiles": [{"device": "...", "rules": [{"maxLights": N, "pipeline": "forward"}, ...]}]}.
Result<std::vector<LightingProfile>> parseLightingProfiles(const std::string& text, const std::string& where);
Result<std::vector<LightingProfile>> loadLightingProfiles(const std::string& path);
// resources/profiles/lighting.json; a missing or broken file is logged and gives none.
std::vector<LightingProfile> loadInstalledLightingProfiles(Log& log);
std::string serializeLightingProfiles(const std::vector<LightingProfile>& profiles);
// The first profile whose device substring occurs in deviceName, else the first "default" one,
// else defaultLightingProfile().
LightingProfile profileForDevice(const std::vector<LightingProfile>& profiles, const std::string& deviceName);
// "forward", "forwardplus", "deferred", "clustered"; false for anything else (auto included).
bool parseLightPipeline(const std::string& name, LightPipeline& out);

} // namespace penumbra
