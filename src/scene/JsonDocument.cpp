// SPDX-License-Identifier: MIT
#include "scene/JsonDocument.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <unordered_set>
#include <vector>

namespace penumbra {
namespace {

bool isJsonSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

Error errorAt(const std::string& name, std::string_view text, size_t offset, std::string_view message) {
    return Error{name + ":" + textLocation(text, offset) + ": " + std::string(message)};
}

// One pass over the raw text that follows only strings and brackets. Malformed input is left to
// the parser: the scan never reports anything about it except depth.
class StructureScan {
public:
    StructureScan(std::string_view text, const std::string& name, size_t maxDepth)
        : mText(text), mName(name), mMaxDepth(maxDepth) {}

    Status run() {
        for (size_t i = 0; i < mText.size(); ++i) {
            const char c = mText[i];
            if (c == '"') {
                const size_t end = stringEnd(i);
                if (end == std::string_view::npos) return {};
                noteString(i, end);
                i = end;
            } else if (c == '{' || c == '[') {
                if (mStack.size() >= mMaxDepth)
                    return errorAt(mName, mText, i, "nested deeper than " + std::to_string(mMaxDepth) + " levels");
                mStack.push_back({c == '{', {}});
            } else if ((c == '}' || c == ']') && !mStack.empty()) {
                mStack.pop_back();
            } else if (c == '-' || (c >= '0' && c <= '9')) {
                const size_t end = numberEnd(i);
                if (Status s = checkNumber(i, end); !s) return s;
                i = end - 1;
            }
        }
        return {};
    }
    const std::optional<Error>& duplicateKey() const { return mDuplicate; }

private:
    struct Level {
        bool object;
        std::unordered_set<std::string_view> keys;
    };

    // Index of the closing quote of the string opening at `open`, or npos.
    size_t stringEnd(size_t open) const {
        for (size_t i = open + 1; i < mText.size(); ++i) {
            if (mText[i] == '\\') ++i;
            else if (mText[i] == '"') return i;
        }
        return std::string_view::npos;
    }

    size_t numberEnd(size_t start) const {
        size_t i = start;
        while (i < mText.size() && std::strchr("+-.eE0123456789", mText[i]) && mText[i] != '\0') ++i;
        return i;
    }

    // nlohmann reports numbers beyond double range without a position, so they are found here.
    Status checkNumber(size_t start, size_t end) const {
        const std::string token(mText.substr(start, end - start));
        if (token.find_first_of("eE") == std::string::npos && token.size() < 300) return {};
        if (!std::isinf(std::strtod(token.c_str(), nullptr))) return {};
        return errorAt(mName, mText, start, "number " + token + " is out of range");
    }

    // Keys are compared as written, so "a" and "\u0061" count as different.
    void noteString(size_t open, size_t close) {
        if (mDuplicate || mStack.empty() || !mStack.back().object) return;
        size_t j = close + 1;
        while (j < mText.size() && isJsonSpace(mText[j])) ++j;
        if (j >= mText.size() || mText[j] != ':') return;
        const std::string_view key = mText.substr(open + 1, close - open - 1);
        if (!mStack.back().keys.insert(key).second)
            mDuplicate = errorAt(mName, mText, open, "duplicate key \"" + std::string(key) + "\"");
    }

    std::string_view mText;
    const std::string& mName;
    size_t mMaxDepth;
    std::vector<Level> mStack;
    std::optional<Error> mDuplicate;
};

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1, column 5: why";
// the location is recomputed by textLocation(), so keep only "why".
std::string parseErrorReason(const char* what) {
    std::string_view s(what);
    const size_t column = s.find("column ");
    const size_t colon = s.find(": ", column == std::string_view::npos ? 0 : column);
    if (colon != std::string_view::npos) return std::string(s.substr(colon + 2));
    const size_t bracket = s.find("] ");
    return std::string(bracket == std::string_view::npos ? s : s.substr(bracket + 2));
}

} // namespace

std::string textLocation(std::string_view text, size_t offset) {
    offset = std::min(offset, text.size());
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset; ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if (byte == '\n') {
            ++line;
            column = 1;
        } else if ((byte & 0xC0u) != 0x80u) {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

Result<Json> parseJsonDocument(std::string_view text, const std::string& nameForErrors, size_t maxDepth) {
    StructureScan scan(text, nameForErrors, maxDepth);
    if (Status s = scan.run(); !s) return s.error();
    try {
        Json doc = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/false);
        if (scan.duplicateKey()) return *scan.duplicateKey();
        return doc;
    } catch (const Json::parse_error& e) {
        // e.byte counts the characters read, the offending one included; a token ended by
        // whitespace is reported at its last character rather than past the end of the line.
        size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        while (offset > 0 && offset < text.size() && isJsonSpace(text[offset])) --offset;
        return errorAt(nameForErrors, text, offset, parseErrorReason(e.what()));
    } catch (const std::exception& e) {
        return Error{nameForErrors + ": cannot parse: " + e.what()};
    }
}

} // namespace penumbra
