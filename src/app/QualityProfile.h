// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "penumbra/core/SceneDescription.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

// One measured setting of a scene on a device: `penumbra --bench quality --scene NAME`.
struct QualityChoice {
    std::vector<std::pair<std::string, std::string>> settings; // parameter key -> value
    double gpuMs = 0.0;              // median GPU frame time
    double misclassification = -1.0; // shadow misclassification against the reference; < 0: not measured
    double psnrDb = -1.0;            // linear HDR PSNR against the reference; < 0: not measured
};

// Every measured choice of one scene on one device (quality.auto's input).
struct SceneQualityProfile {
    std::string device; // substring of the Vulkan device name (the full name when written by --save-profile)
    std::string scene;
    std::string date;
    uint32_t width = 0, height = 0;
    std::vector<QualityChoice> choices;
};

// {"format": "penumbra-quality-profile", "version": 1, "profiles": [{"device", "scene", "date",
//  "width", "height", "choices": [{"settings": {...}, "gpuMs", "misclassification", "psnrDb"}]}]}
Result<std::vector<SceneQualityProfile>> parseQualityProfiles(const std::string& text, const std::string& where);
std::string serializeQualityProfiles(const std::vector<SceneQualityProfile>& profiles);
// A missing file gives no profiles; a broken one an error naming it.
Result<std::vector<SceneQualityProfile>> loadQualityProfiles(const std::string& path);
// Replaces the profile of the same device and scene (or adds it) and writes the file atomically.
Status saveQualityProfile(const std::string& path, const SceneQualityProfile& profile);
// resources/profiles/quality.json
std::string installedQualityProfilePath();

// The profile whose device occurs in deviceName, for `scene`; null if none.
const SceneQualityProfile* findQualityProfile(const std::vector<SceneQualityProfile>& profiles,
                                              const std::string& deviceName, const std::string& scene);
// The fastest choice meeting every bound of the budget; none if no choice does.
std::optional<QualityChoice> cheapestWithin(const SceneQualityProfile& profile, const QualityBudget& budget);
bool meets(const QualityChoice& choice, const QualityBudget& budget);

} // namespace penumbra
