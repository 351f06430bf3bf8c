// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

enum class ParamType { Float, Int, Bool, Enum, Color };

// One registered parameter. `target` is a caller-owned field whose type follows `type`:
// float* (Float), int* (Int, Enum), bool* (Bool), glm::vec3* (Color).
// Inclusive ranges: Float/Int as registered; Enum 0..enumNames.size()-1; Bool 0..1;
// Color 0..+infinity per component (HDR).
struct Param {
    std::string key;
    ParamType type = ParamType::Float;
    void* target = nullptr;
    float minValue = 0.0f;
    float maxValue = 0.0f;
    std::vector<std::string> enumNames;
    std::string description;
    // Float: the value as text (set, get, the range, the editor) is *target times scale, so one
    // field can be offered in a second unit (sun.illuminance in lux is sun.intensity's field).
    float scale = 1.0f;
};

// Binds dotted keys ("shadow.resolution") to fields of caller-owned settings structs, for
// `--set key=value` and the editor UI. Targets must outlive the registry or be removed with
// clear(). Keys are matched exactly; they must be non-empty, unique (asserted) and contain no
// '=' or whitespace. Not thread-safe.
class ParameterRegistry {
public:
    void addFloat(std::string key, float* target, float minValue, float maxValue, std::string description = {});
    // As addFloat, with the value as text being *target * scale (scale > 0); the range is in those units.
    void addScaledFloat(std::string key, float* target, float scale, float minValue, float maxValue,
                        std::string description = {});
    // |minValue|, |maxValue| <= 2^24 so that Param's float range is exact.
    void addInt(std::string key, int* target, int minValue, int maxValue, std::string description = {});
    void addBool(std::string key, bool* target, std::string description = {});
    // names: non-empty and unique (case-insensitively); *target is the index into names.
    void addEnum(std::string key, int* target, std::vector<std::string> names, std::string description = {});
    // Text form "r,g,b", each component finite and >= 0 (HDR colours allowed).
    void addColor(std::string key, glm::vec3* target, std::string description = {});

    // Parses `text` (surrounding whitespace ignored), range-checks it, writes the target and
    // bumps revision(). On error nothing is written and the message names the key and the reason.
    // Float: finite decimal number. Int: integer (no fraction or exponent). Bool: true/false,
    // 1/0, on/off (case-insensitive). Enum: a name (case-insensitive) or its index.
    Status set(std::string_view key, std::string_view text);
    // Current value in the form set() accepts (enum as its name, colour as "r,g,b").
    std::optional<std::string> get(std::string_view key) const;
    // The pointer stays valid until the next add*() or clear().
    const Param* find(std::string_view key) const;
    // In registration order.
    const std::vector<Param>& params() const { return mParams; }
    // Registered keys near `key`, closest first (ties in registration order): by case-insensitive
    // Levenshtein distance, or a matching (or nearly matching) segment after the last '.'.
    std::vector<std::string> nearMatches(std::string_view key, size_t maxCount = 3) const;

    // Changes whenever a value may have changed (set(), touch(), clear()); never decreases.
    uint64_t revision() const { return mRevision; }
    // For callers that write a target directly (the editor UI).
    void touch() { ++mRevision; }
    void clear();

private:
    void add(Param param);

    std::vector<Param> mParams;
    std::map<std::string, size_t, std::less<>> mIndex;
    uint64_t mRevision = 0;
};

// Case-insensitive (ASCII) Levenshtein distance.
size_t editDistance(std::string_view a, std::string_view b);

} // namespace penumbra
