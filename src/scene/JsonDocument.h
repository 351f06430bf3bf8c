// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Result.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace penumbra {

using Json = nlohmann::ordered_json;

// "line:column" (both 1-based, column in UTF-8 code points) of the byte at `offset`.
std::string textLocation(std::string_view text, size_t offset);

// Parses `text` into a document without throwing. Before the document is built, nesting deeper
// than `maxDepth` is refused (so no input can exhaust the stack or memory through depth); after
// it is built, a key repeated within one object is refused. Errors read
// "name:line:column: message".
Result<Json> parseJsonDocument(std::string_view text, const std::string& nameForErrors, size_t maxDepth);

} // namespace penumbra
