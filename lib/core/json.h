// JSON from files that come from elsewhere (artifact headers, checkpoint sidecars, motion files,
// tokenizers): parse errors become one FormatError naming the file, and nesting is bounded,
// because a million nested brackets parse fine and then overflow the stack when the value is
// copied or destroyed.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace csi::core {

// Deeper than any file csi reads or writes (they nest at most 5 levels).
constexpr int kMaxJsonDepth = 64;

// Parses `text`; throws FormatError "WHERE: not valid JSON (...)" or "WHERE: JSON nested deeper
// than 64 levels".
nlohmann::json ParseJson(const std::string& text, const std::string& where);

}  // namespace csi::core
