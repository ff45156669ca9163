#include "core/random_state.h"

#include <sstream>

#include "core/error.h"

namespace csi::core {

std::string RandomStateText(const std::mt19937_64& engine) {
  std::ostringstream out;
  out << engine;
  return out.str();
}

std::mt19937_64 RandomStateFromText(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::mt19937_64 engine;
  if (!(in >> engine)) throw FormatError(what + ": unreadable random-generator state");
  return engine;
}

}  // namespace csi::core
