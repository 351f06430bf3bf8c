// SPDX-License-Identifier: MIT
#include "assets/GltfVersion.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace penumbra {
namespace {

using Json = nlohmann::json;

// asset.version or asset.minVersion as written in the file.
struct Field {
    bool present = false;
    bool isString = false;
    std::string text; // the string itself, or a description of the value ("the number 1")
};

// nlohmann SAX handler: records the two fields of the top-level "asset" object and stops at its
// end, so the rest of the file is neither parsed nor stored. `complete` once that end was seen.
class AssetFields {
public:
    bool null() { return value(false, "null"); }
    bool boolean(bool v) { return value(false, v ? "true" : "false"); }
    bool number_integer(Json::number_integer_t v) { return value(false, "the number " + std::to_string(v)); }
    bool number_unsigned(Json::number_unsigned_t v) { return value(false, "the number " + std::to_string(v)); }
    bool number_float(Json::number_float_t, const Json::string_t& text) {
        return value(false, "the number " + text.substr(0, 40) + (text.size() > 40 ? "..." : ""));
    }
    bool string(Json::string_t& v) { return value(true, v); }
    bool binary(Json::binary_t&) { return value(false, "binary data"); }
    bool start_object(std::size_t) { return open(true); }
    bool start_array(std::size_t) { return open(false); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(Json::string_t& name) {
        if (mDepth == 1) mRootKey = name;
        if (mDepth == 2 && mInAsset) mAssetKey = name;
        return true;
    }
    // Syntax errors are tinygltf's to report.
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

    bool complete = false;
    Field version;
    Field minVersion;

private:
    Field* field() {
        if (!mInAsset || mDepth != 2) return nullptr;
        if (mAssetKey == "version") return &version;
        if (mAssetKey == "minVersion") return &minVersion;
        return nullptr;
    }
    bool value(bool isString, std::string text) {
        if (Field* f = field()) *f = Field{true, isString, std::move(text)};
        return true;
    }
    bool open(bool object) {
        value(false, object ? "an object" : "an array");
        if (mDepth == 1 && mRootKey == "asset" && object) mInAsset = true;
        ++mDepth;
        return true;
    }
    bool close() {
        --mDepth;
        if (mInAsset && mDepth == 1) {
            mInAsset = false;
            complete = true;
            return false; // everything needed is read
        }
        return true;
    }

    int mDepth = 0;
    bool mInAsset = false;
    std::string mRootKey;
    std::string mAssetKey;
};

struct Version {
    int major = 0;
    int minor = 0;
};

bool parseNumber(std::string_view digits, int& out) {
    if (digits.empty() || digits.size() > 9) return false;
    out = 0;
    for (char c : digits) {
        if (c < '0' || c > '9') return false;
        out = out * 10 + (c - '0');
    }
    return true;
}

// The glTF schema's pattern "^[0-9]+\.[0-9]+$".
std::optional<Version> parseVersion(const std::string& text) {
    const size_t dot = text.find('.');
    if (dot == std::string::npos) return std::nullopt;
    Version v;
    const std::string_view view(text);
    if (!parseNumber(view.substr(0, dot), v.major) || !parseNumber(view.substr(dot + 1), v.minor)) return std::nullopt;
    return v;
}

// The string for a message: at most 40 characters, control and non-ASCII bytes shown as '?'.
std::string printable(const std::string& text) {
    std::string out = "\"";
    for (size_t i = 0; i < text.size() && i < 40; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        out += c >= 0x20 && c < 0x7F ? char(c) : '?';
    }
    return out + (text.size() > 40 ? "...\"" : "\"");
}

} // namespace

Status checkGltfVersion(const JsonText& json, const std::string& fileName) {
    AssetFields fields;
    Json::sax_parse(json.text, json.text + json.size, &fields);
    if (!fields.complete) return {};
    const std::string supported = "; only glTF " + std::to_string(kGltfMajorVersion) + ".x is supported";
    if (!fields.version.present) return Error{fileName + ": asset.version is missing" + supported};
    if (!fields.version.isString) {
        return Error{fileName + ": asset.version is " + fields.version.text + ", not a string such as \"2.0\"" +
                     supported};
    }
    const std::optional<Version> version = parseVersion(fields.version.text);
    if (!version) {
        return Error{fileName + ": asset.version " + printable(fields.version.text) +
                     " is not a glTF version (MAJOR.MINOR)" + supported};
    }
    if (version->major != kGltfMajorVersion) {
        return Error{fileName + ": asset.version " + printable(fields.version.text) + ": glTF " +
                     std::to_string(version->major) + "." + std::to_string(version->minor) + " is not supported" +
                     supported};
    }
    if (!fields.minVersion.present) return {};
    if (!fields.minVersion.isString) {
        return Error{fileName + ": asset.minVersion is " + fields.minVersion.text + ", not a string such as \"2.0\""};
    }
    const std::optional<Version> minimum = parseVersion(fields.minVersion.text);
    if (!minimum) {
        return Error{fileName + ": asset.minVersion " + printable(fields.minVersion.text) +
                     " is not a glTF version (MAJOR.MINOR)"};
    }
    if (minimum->major > kGltfMajorVersion ||
        (minimum->major == kGltfMajorVersion && minimum->minor > kGltfMinorVersion)) {
        return Error{fileName + ": asset.minVersion " + printable(fields.minVersion.text) + ": the file needs glTF " +
                     std::to_string(minimum->major) + "." + std::to_string(minimum->minor) +
                     " or newer; this loader supports glTF " + std::to_string(kGltfMajorVersion) + "." +
                     std::to_string(kGltfMinorVersion)};
    }
    return {};
}

} // namespace penumbra
