// SPDX-License-Identifier: MIT
#include "scene/SceneSettings.h"

#include <utility>
#include <vector>

namespace penumbra {
namespace {

std::string pointerOf(const std::string& key) {
    std::string out = "/settings/";
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

} // namespace

Status applySceneSettings(const SceneDescription& scene, ParameterRegistry& registry, const std::string& nameForErrors) {
    std::vector<std::pair<std::string, std::string>> previous;
    const auto restore = [&] {
        for (auto it = previous.rbegin(); it != previous.rend(); ++it) (void)registry.set(it->first, it->second);
    };
    for (const auto& [key, text] : scene.settings) {
        const std::optional<std::string> before = registry.get(key);
        if (!before) {
            std::string hint;
            for (const std::string& near : registry.nearMatches(key)) hint += (hint.empty() ? " (did you mean " : ", ") + near;
            restore();
            return Error{nameForErrors + ": " + pointerOf(key) + ": unknown parameter" + (hint.empty() ? "" : hint + "?)")};
        }
        if (Status s = registry.set(key, text); !s) {
            restore();
            return Error{nameForErrors + ": " + pointerOf(key) + ": " + s.error().message};
        }
        previous.emplace_back(key, *before);
    }
    return {};
}

} // namespace penumbra
