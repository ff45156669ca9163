#include "core/json.h"

#include "core/error.h"

namespace csi::core {
namespace {

struct TooDeep {};

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& where) {
  // The callback sees each value's depth as the parser opens it; refusing there keeps the
  // partial value shallow.
  auto bounded = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, bounded);
  } catch (const TooDeep&) {
    throw FormatError(where + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels",
                      "a damaged or hostile file");
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(where + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace csi::core
