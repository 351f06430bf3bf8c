// SPDX-License-Identifier: MIT
#include "penumbra/core/ParameterRegistry.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <system_error>
#include <utility>

namespace penumbra {

namespace {

constexpr int kMaxExactInt = 1 << 24;

std::string concat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (std::string_view part : parts) out.append(part);
    return out;
}

char toLower(char c) {
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return toLower(x) == toLower(y); });
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

std::string_view lastSegment(std::string_view key) {
    size_t dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string formatFloat(float value) {
    std::array<char, 64> buffer{};
    auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (ec != std::errc{}) return "?";
    return std::string(buffer.data(), end);
}

std::string formatRange(const Param& param) {
    if (param.type == ParamType::Float)
        return concat({"[", formatFloat(param.minValue), ", ", formatFloat(param.maxValue), "]"});
    return concat({"[", std::to_string(static_cast<long long>(param.minValue)), ", ",
                   std::to_string(static_cast<long long>(param.maxValue)), "]"});
}

std::string quoted(std::string_view text) {
    return concat({"'", text, "'"});
}

Error paramError(const Param& param, std::string_view why) {
    return Error{concat({param.key, ": ", why})};
}

enum class Parse { Ok, Invalid, OutOfRange };

// The whole of `text` must be the number; a single leading '+' is allowed.
std::string_view stripPlus(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    return text;
}

Parse parseDouble(std::string_view text, double& out) {
    text = stripPlus(text);
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out, std::chars_format::general);
    if (ptr != end || text.empty()) return Parse::Invalid;
    if (ec == std::errc::result_out_of_range) return Parse::OutOfRange;
    if (ec != std::errc{}) return Parse::Invalid;
    return Parse::Ok;
}

Parse parseInt(std::string_view text, long long& out) {
    text = stripPlus(text);
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    if (ptr != end || text.empty()) return Parse::Invalid;
    if (ec == std::errc::result_out_of_range) return Parse::OutOfRange;
    if (ec != std::errc{}) return Parse::Invalid;
    return Parse::Ok;
}

Status setFloat(const Param& param, std::string_view text) {
    double value = 0.0;
    Parse parse = parseDouble(text, value);
    if (parse == Parse::Invalid) return paramError(param, quoted(text) + " is not a number");
    if (parse == Parse::Ok && !std::isfinite(value))
        return paramError(param, quoted(text) + " is not a finite number");
    // Compared as float so that "0.1" passes a range bound registered as 0.1f.
    bool representable = parse == Parse::Ok && std::abs(value) <= std::numeric_limits<float>::max();
    float asFloat = representable ? static_cast<float>(value) : 0.0f;
    if (!representable || asFloat < param.minValue || asFloat > param.maxValue)
        return paramError(param, concat({"value ", text, " is out of range ", formatRange(param)}));
    *static_cast<float*>(param.target) = param.scale == 1.0f ? asFloat : asFloat / param.scale;
    return Status::success();
}

Status setInt(const Param& param, std::string_view text) {
    long long value = 0;
    Parse parse = parseInt(text, value);
    if (parse == Parse::Invalid) {
        double asDouble = 0.0;
        if (parseDouble(text, asDouble) != Parse::Invalid)
            return paramError(param, quoted(text) + " is not an integer");
        return paramError(param, quoted(text) + " is not a number");
    }
    if (parse == Parse::OutOfRange || static_cast<double>(value) < param.minValue ||
        static_cast<double>(value) > param.maxValue)
        return paramError(param, concat({"value ", text, " is out of range ", formatRange(param)}));
    *static_cast<int*>(param.target) = static_cast<int>(value);
    return Status::success();
}

Status setBool(const Param& param, std::string_view text) {
    constexpr std::array<std::string_view, 3> kTrue = {"true", "1", "on"};
    constexpr std::array<std::string_view, 3> kFalse = {"false", "0", "off"};
    auto matches = [text](std::string_view word) { return equalsIgnoreCase(text, word); };
    bool* target = static_cast<bool*>(param.target);
    if (std::any_of(kTrue.begin(), kTrue.end(), matches)) {
        *target = true;
    } else if (std::any_of(kFalse.begin(), kFalse.end(), matches)) {
        *target = false;
    } else {
        return paramError(param, quoted(text) + " is not a boolean (true/false, 1/0, on/off)");
    }
    return Status::success();
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& name : names) {
        if (!joined.empty()) joined += ", ";
        joined += name;
    }
    return joined;
}

Status setEnum(const Param& param, std::string_view text) {
    int* target = static_cast<int*>(param.target);
    for (size_t i = 0; i < param.enumNames.size(); ++i) {
        if (equalsIgnoreCase(text, param.enumNames[i])) {
            *target = static_cast<int>(i);
            return Status::success();
        }
    }
    long long index = 0;
    Parse parse = parseInt(text, index);
    if (parse == Parse::Invalid)
        return paramError(param, concat({quoted(text), " is not one of ", joinNames(param.enumNames)}));
    if (parse == Parse::OutOfRange || index < 0 || index >= static_cast<long long>(param.enumNames.size()))
        return paramError(param, concat({"index ", text, " is out of range ", formatRange(param), " (",
                                         joinNames(param.enumNames), ")"}));
    *target = static_cast<int>(index);
    return Status::success();
}

Status setColor(const Param& param, std::string_view text) {
    std::array<float, 3> rgb{};
    std::string_view rest = text;
    size_t count = 0;
    while (true) {
        size_t comma = rest.find(',');
        std::string_view part = trim(rest.substr(0, comma));
        if (count == rgb.size())
            return paramError(param, quoted(text) + " is not a colour r,g,b (e.g. 1,0.9,0.8)");
        double value = 0.0;
        Parse parse = parseDouble(part, value);
        if (parse == Parse::Invalid) {
            if (part.empty())
                return paramError(param, quoted(text) + " is not a colour r,g,b (e.g. 1,0.9,0.8)");
            return paramError(param, concat({quoted(part), " in ", quoted(text), " is not a number"}));
        }
        if (parse == Parse::OutOfRange || !std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max())
            return paramError(param, concat({quoted(part), " in ", quoted(text), " is not a finite number"}));
        if (value < 0.0)
            return paramError(param, concat({"component ", part, " in ", quoted(text),
                                             " is negative (colour components must be >= 0)"}));
        rgb[count++] = static_cast<float>(value);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    if (count != rgb.size())
        return paramError(param, quoted(text) + " is not a colour r,g,b (e.g. 1,0.9,0.8)");
    *static_cast<glm::vec3*>(param.target) = glm::vec3(rgb[0], rgb[1], rgb[2]);
    return Status::success();
}

[[maybe_unused]] bool validKey(std::string_view key) {
    return !key.empty() && std::none_of(key.begin(), key.end(), [](char c) { return c == '=' || isSpace(c); });
}

} // namespace

size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> previous(b.size() + 1);
    std::vector<size_t> current(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t substitution = previous[j - 1] + (toLower(a[i - 1]) == toLower(b[j - 1]) ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

void ParameterRegistry::add(Param param) {
    assert(validKey(param.key) && "parameter keys are non-empty, without '=' or whitespace");
    assert(param.target != nullptr);
    assert(mIndex.find(param.key) == mIndex.end() && "duplicate parameter key");
    mIndex.emplace(param.key, mParams.size());
    mParams.push_back(std::move(param));
}

void ParameterRegistry::addFloat(std::string key, float* target, float minValue, float maxValue,
                                 std::string description) {
    assert(std::isfinite(minValue) && std::isfinite(maxValue) && minValue <= maxValue);
    add(Param{std::move(key), ParamType::Float, target, minValue, maxValue, {}, std::move(description)});
}

void ParameterRegistry::addScaledFloat(std::string key, float* target, float scale, float minValue, float maxValue,
                                       std::string description) {
    assert(std::isfinite(scale) && scale > 0.0f);
    assert(std::isfinite(minValue) && std::isfinite(maxValue) && minValue <= maxValue);
    add(Param{std::move(key), ParamType::Float, target, minValue, maxValue, {}, std::move(description), scale});
}

void ParameterRegistry::addInt(std::string key, int* target, int minValue, int maxValue, std::string description) {
    assert(minValue <= maxValue);
    assert(minValue >= -kMaxExactInt && maxValue <= kMaxExactInt && "int range must be exact as float");
    add(Param{std::move(key), ParamType::Int, target, static_cast<float>(minValue), static_cast<float>(maxValue), {},
              std::move(description)});
}

void ParameterRegistry::addBool(std::string key, bool* target, std::string description) {
    add(Param{std::move(key), ParamType::Bool, target, 0.0f, 1.0f, {}, std::move(description)});
}

void ParameterRegistry::addEnum(std::string key, int* target, std::vector<std::string> names,
                                std::string description) {
    assert(!names.empty());
    for (size_t i = 0; i < names.size(); ++i) {
        assert(!names[i].empty());
        for (size_t j = 0; j < i; ++j) assert(!equalsIgnoreCase(names[i], names[j]) && "duplicate enum name");
    }
    float maxIndex = static_cast<float>(names.size() - 1);
    add(Param{std::move(key), ParamType::Enum, target, 0.0f, maxIndex, std::move(names), std::move(description)});
}

void ParameterRegistry::addColor(std::string key, glm::vec3* target, std::string description) {
    add(Param{std::move(key), ParamType::Color, target, 0.0f, std::numeric_limits<float>::infinity(), {},
              std::move(description)});
}

Status ParameterRegistry::set(std::string_view key, std::string_view text) {
    const Param* param = find(key);
    if (param == nullptr) {
        std::string message = concat({"unknown parameter ", quoted(key)});
        std::vector<std::string> near = nearMatches(key);
        if (!near.empty()) {
            message += " (did you mean: ";
            for (size_t i = 0; i < near.size(); ++i) {
                if (i > 0) message += ", ";
                message += near[i];
            }
            message += "?)";
        }
        return Error{std::move(message)};
    }
    text = trim(text);
    Status status;
    switch (param->type) {
    case ParamType::Float: status = setFloat(*param, text); break;
    case ParamType::Int: status = setInt(*param, text); break;
    case ParamType::Bool: status = setBool(*param, text); break;
    case ParamType::Enum: status = setEnum(*param, text); break;
    case ParamType::Color: status = setColor(*param, text); break;
    }
    if (status) ++mRevision;
    return status;
}

std::optional<std::string> ParameterRegistry::get(std::string_view key) const {
    const Param* param = find(key);
    if (param == nullptr) return std::nullopt;
    switch (param->type) {
    case ParamType::Float: return formatFloat(*static_cast<const float*>(param->target) * param->scale);
    case ParamType::Int: return std::to_string(*static_cast<const int*>(param->target));
    case ParamType::Bool: return std::string(*static_cast<const bool*>(param->target) ? "true" : "false");
    case ParamType::Enum: {
        int index = *static_cast<const int*>(param->target);
        if (index >= 0 && static_cast<size_t>(index) < param->enumNames.size())
            return param->enumNames[static_cast<size_t>(index)];
        return std::to_string(index);
    }
    case ParamType::Color: {
        const glm::vec3& c = *static_cast<const glm::vec3*>(param->target);
        return concat({formatFloat(c.r), ",", formatFloat(c.g), ",", formatFloat(c.b)});
    }
    }
    return std::nullopt;
}

const Param* ParameterRegistry::find(std::string_view key) const {
    auto it = mIndex.find(key);
    return it == mIndex.end() ? nullptr : &mParams[it->second];
}

std::vector<std::string> ParameterRegistry::nearMatches(std::string_view key, size_t maxCount) const {
    // A third of the longer string may differ; a last segment (after '.') that matches, or nearly
    // matches, counts as one edit more than its own distance so whole-key matches rank first.
    auto allowed = [](std::string_view a, std::string_view b) {
        return std::max<size_t>(1, std::max(a.size(), b.size()) / 3);
    };
    std::string_view keySegment = lastSegment(key);
    std::vector<std::pair<size_t, size_t>> scored; // (score, registration index)
    for (size_t i = 0; i < mParams.size(); ++i) {
        const std::string& candidate = mParams[i].key;
        size_t best = std::numeric_limits<size_t>::max();
        size_t full = editDistance(key, candidate);
        if (full <= allowed(key, candidate)) best = full;
        std::string_view segment = lastSegment(candidate);
        size_t segmentDistance = editDistance(keySegment, segment);
        if (!keySegment.empty() && (segmentDistance == 0 || segmentDistance <= allowed(keySegment, segment) - 1))
            best = std::min(best, segmentDistance + 1);
        if (best != std::numeric_limits<size_t>::max()) scored.emplace_back(best, i);
    }
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> result;
    for (size_t i = 0; i < scored.size() && result.size() < maxCount; ++i)
        result.push_back(mParams[scored[i].second].key);
    return result;
}

void ParameterRegistry::clear() {
    mParams.clear();
    mIndex.clear();
    ++mRevision;
}

} // namespace penumbra
