// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"
#include "scene/JsonDocument.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// Returns the error of a Status-valued expression from the enclosing function.
#define PENUMBRA_SCENE_CHECK(expr)                                    \
    do {                                                              \
        if (::penumbra::Status penumbraStatus_ = (expr); !penumbraStatus_) \
            return penumbraStatus_.error();                           \
    } while (0)

namespace penumbra {

// Numbers a field accepts; every accepted number is also finite as a float.
struct NumberRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minExclusive = false;

    static NumberRange any() { return {}; }
    static NumberRange positive(double max = std::numeric_limits<double>::infinity()) { return {0.0, max, true}; }
    static NumberRange between(double lo, double hi) { return {lo, hi, false}; }
    bool contains(double v) const;
    // "a finite number", "a finite number > 0", "a finite number in [0, 1]" ...
    std::string describe() const;
};

// Where messages about one document go. Messages read "file: /json/pointer: what".
struct JsonDiagnostics {
    std::string file;
    std::vector<std::string> warnings;

    Error error(const std::string& pointer, std::string_view what) const;
    void warn(const std::string& pointer, std::string_view what);
};

// RFC 6901 pointers ("" is the document).
std::string childPointer(const std::string& parent, std::string_view key);
std::string childPointer(const std::string& parent, size_t index);
// Shortest text that reads back as `v`; integral values below 2^53 without exponent ("1000000").
std::string formatNumber(double v);
// A short human form of a value for messages: 12, "text", true, an array ...
std::string describeJson(const Json& value);

// Reads one JSON value as a number or integer, with the messages the readers below use.
Status readNumber(const Json& value, const std::string& pointer, const NumberRange& range, float& out,
                  const JsonDiagnostics& diag);
Status readInteger(const Json& value, const std::string& pointer, int64_t min, int64_t max, int64_t& out,
                   const JsonDiagnostics& diag);

// Typed access to the members of one JSON object. Optional members leave `out` unchanged when
// absent. Members never looked at are reported by finish() as "unknown key" warnings.
class JsonObjectReader {
public:
    // Error unless `value` is an object. `value` must outlive the reader.
    static Result<JsonObjectReader> open(const Json& value, std::string pointer, JsonDiagnostics& diag);

    const std::string& pointer() const { return mPointer; }
    std::string pointerOf(std::string_view key) const { return childPointer(mPointer, key); }
    Error error(std::string_view key, std::string_view what) const { return mDiag->error(pointerOf(key), what); }
    Error missing(std::string_view key) const { return error(key, "required key is missing"); }

    // The member, marked as used; null when absent.
    const Json* take(std::string_view key);
    Status readFloat(std::string_view key, float& out, const NumberRange& range);
    Status readUint(std::string_view key, uint32_t& out, uint32_t min, uint32_t max);
    Status readInt(std::string_view key, int& out, int min, int max);
    Status readBool(std::string_view key, bool& out);
    Status readString(std::string_view key, std::string& out);
    // An array of exactly `count` numbers: shape errors are reported at the array, range
    // errors at the element.
    Status readFloats(std::string_view key, float* out, size_t count, const NumberRange& range);
    Status readUints(std::string_view key, uint32_t* out, size_t count, uint32_t min, uint32_t max);
    Status readVec2(std::string_view key, glm::vec2& out, const NumberRange& range);
    Status readVec3(std::string_view key, glm::vec3& out, const NumberRange& range);
    // One of `names` (exactly); `index` is its position.
    Status readChoice(std::string_view key, std::span<const std::string_view> names, size_t& index);

    void finish();

private:
    JsonObjectReader(const Json& object, std::string pointer, JsonDiagnostics& diag)
        : mObject(&object), mPointer(std::move(pointer)), mDiag(&diag) {}

    const Json* mObject;
    std::string mPointer;
    JsonDiagnostics* mDiag;
    std::vector<std::string> mUsed;
};

} // namespace penumbra
