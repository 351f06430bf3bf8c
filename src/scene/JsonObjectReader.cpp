// SPDX-License-Identifier: MIT
#include "scene/JsonObjectReader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace penumbra {
namespace {

constexpr double kMaxExactInteger = 9007199254740992.0; // 2^53

// The value as an integer when it is one (12 and 12.0 both are); otherwise false.
bool integerValue(const Json& value, int64_t& out) {
    if (value.is_number_unsigned()) {
        const auto u = value.get<uint64_t>();
        if (u > uint64_t(std::numeric_limits<int64_t>::max())) return false;
        out = int64_t(u);
        return true;
    }
    if (value.is_number_integer()) {
        out = value.get<int64_t>();
        return true;
    }
    if (!value.is_number_float()) return false;
    const double d = value.get<double>();
    if (!std::isfinite(d) || d != std::floor(d) || std::fabs(d) > kMaxExactInteger) return false;
    out = int64_t(d);
    return true;
}

std::string integerRange(int64_t min, int64_t max) {
    return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
}

} // namespace

std::string formatNumber(double v) {
    if (std::isinf(v)) return v > 0 ? "infinity" : "-infinity";
    if (v == std::floor(v) && std::fabs(v) < kMaxExactInteger && !(v == 0.0 && std::signbit(v)))
        return std::to_string(static_cast<long long>(v));
    std::array<char, 64> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    return ec == std::errc{} ? std::string(buffer.data(), end) : "?";
}

bool NumberRange::contains(double v) const {
    if (!(v <= max)) return false;
    return minExclusive ? v > min : v >= min;
}

std::string NumberRange::describe() const {
    const bool hasMin = std::isfinite(min), hasMax = std::isfinite(max);
    std::string s = "a finite number";
    if (hasMin && hasMax)
        s += " in " + std::string(minExclusive ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) + "]";
    else if (hasMin)
        s += std::string(minExclusive ? " > " : " >= ") + formatNumber(min);
    else if (hasMax)
        s += " <= " + formatNumber(max);
    return s;
}

Error JsonDiagnostics::error(const std::string& pointer, std::string_view what) const {
    return Error{file + ": " + (pointer.empty() ? "/" : pointer) + ": " + std::string(what)};
}

void JsonDiagnostics::warn(const std::string& pointer, std::string_view what) {
    warnings.push_back(file + ": " + (pointer.empty() ? "/" : pointer) + ": " + std::string(what));
}

std::string childPointer(const std::string& parent, std::string_view key) {
    std::string out = parent + "/";
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string childPointer(const std::string& parent, size_t index) { return parent + "/" + std::to_string(index); }

std::string describeJson(const Json& value) {
    switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case Json::value_t::number_integer: return std::to_string(value.get<int64_t>());
    case Json::value_t::number_unsigned: return std::to_string(value.get<uint64_t>());
    case Json::value_t::number_float: return formatNumber(value.get<double>());
    case Json::value_t::string: {
        const auto& s = value.get_ref<const std::string&>();
        return s.size() <= 40 ? "\"" + s + "\"" : "\"" + s.substr(0, 37) + "...\"";
    }
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "a value";
    }
}

Status readNumber(const Json& value, const std::string& pointer, const NumberRange& range, float& out,
                  const JsonDiagnostics& diag) {
    if (!value.is_number()) return diag.error(pointer, "expected " + range.describe() + ", got " + describeJson(value));
    const double d = value.get<double>();
    const auto f = static_cast<float>(d);
    if (!std::isfinite(f) || !range.contains(d))
        return diag.error(pointer, "expected " + range.describe() + ", got " + describeJson(value));
    out = f;
    return {};
}

Status readInteger(const Json& value, const std::string& pointer, int64_t min, int64_t max, int64_t& out,
                   const JsonDiagnostics& diag) {
    int64_t v = 0;
    if (!integerValue(value, v) || v < min || v > max)
        return diag.error(pointer, "expected " + integerRange(min, max) + ", got " + describeJson(value));
    out = v;
    return {};
}

Result<JsonObjectReader> JsonObjectReader::open(const Json& value, std::string pointer, JsonDiagnostics& diag) {
    if (!value.is_object()) return diag.error(pointer, "expected an object, got " + describeJson(value));
    return JsonObjectReader(value, std::move(pointer), diag);
}

const Json* JsonObjectReader::take(std::string_view key) {
    const auto it = mObject->find(key);
    if (it == mObject->end()) return nullptr;
    mUsed.emplace_back(key);
    return &*it;
}

Status JsonObjectReader::readFloat(std::string_view key, float& out, const NumberRange& range) {
    const Json* v = take(key);
    return v ? readNumber(*v, pointerOf(key), range, out, *mDiag) : Status{};
}

Status JsonObjectReader::readUint(std::string_view key, uint32_t& out, uint32_t min, uint32_t max) {
    const Json* v = take(key);
    if (!v) return {};
    int64_t i = 0;
    PENUMBRA_SCENE_CHECK(readInteger(*v, pointerOf(key), min, max, i, *mDiag));
    out = static_cast<uint32_t>(i);
    return {};
}

Status JsonObjectReader::readInt(std::string_view key, int& out, int min, int max) {
    const Json* v = take(key);
    if (!v) return {};
    int64_t i = 0;
    PENUMBRA_SCENE_CHECK(readInteger(*v, pointerOf(key), min, max, i, *mDiag));
    out = static_cast<int>(i);
    return {};
}

Status JsonObjectReader::readBool(std::string_view key, bool& out) {
    const Json* v = take(key);
    if (!v) return {};
    if (!v->is_boolean()) return error(key, "expected true or false, got " + describeJson(*v));
    out = v->get<bool>();
    return {};
}

Status JsonObjectReader::readString(std::string_view key, std::string& out) {
    const Json* v = take(key);
    if (!v) return {};
    if (!v->is_string()) return error(key, "expected a string, got " + describeJson(*v));
    out = v->get<std::string>();
    return {};
}

Status JsonObjectReader::readFloats(std::string_view key, float* out, size_t count, const NumberRange& range) {
    const Json* v = take(key);
    if (!v) return {};
    const std::string shape = "expected an array of " + std::to_string(count) + " finite numbers";
    if (!v->is_array() || v->size() != count) return error(key, shape + ", got " + describeJson(*v));
    for (const Json& item : *v) {
        if (!item.is_number() || !std::isfinite(static_cast<float>(item.get<double>()))) return error(key, shape);
    }
    for (size_t i = 0; i < count; ++i)
        PENUMBRA_SCENE_CHECK(readNumber((*v)[i], childPointer(pointerOf(key), i), range, out[i], *mDiag));
    return {};
}

Status JsonObjectReader::readUints(std::string_view key, uint32_t* out, size_t count, uint32_t min, uint32_t max) {
    const Json* v = take(key);
    if (!v) return {};
    if (!v->is_array() || v->size() != count)
        return error(key, "expected an array of " + std::to_string(count) + " integers, got " + describeJson(*v));
    for (size_t i = 0; i < count; ++i) {
        int64_t value = 0;
        PENUMBRA_SCENE_CHECK(readInteger((*v)[i], childPointer(pointerOf(key), i), min, max, value, *mDiag));
        out[i] = static_cast<uint32_t>(value);
    }
    return {};
}

Status JsonObjectReader::readVec2(std::string_view key, glm::vec2& out, const NumberRange& range) {
    glm::vec2 v = out;
    PENUMBRA_SCENE_CHECK(readFloats(key, &v.x, 2, range));
    out = v;
    return {};
}

Status JsonObjectReader::readVec3(std::string_view key, glm::vec3& out, const NumberRange& range) {
    glm::vec3 v = out;
    PENUMBRA_SCENE_CHECK(readFloats(key, &v.x, 3, range));
    out = v;
    return {};
}

Status JsonObjectReader::readChoice(std::string_view key, std::span<const std::string_view> names, size_t& index) {
    const Json* v = take(key);
    if (!v) return {};
    if (v->is_string()) {
        const auto& s = v->get_ref<const std::string&>();
        const auto it = std::find(names.begin(), names.end(), std::string_view(s));
        if (it != names.end()) {
            index = size_t(it - names.begin());
            return {};
        }
    }
    std::string list;
    for (std::string_view n : names) list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
    return error(key, "expected one of " + list + ", got " + describeJson(*v));
}

void JsonObjectReader::finish() {
    for (auto it = mObject->begin(); it != mObject->end(); ++it) {
        if (std::find(mUsed.begin(), mUsed.end(), it.key()) == mUsed.end())
            mDiag->warn(pointerOf(it.key()), "unknown key, ignored");
    }
}

} // namespace penumbra
