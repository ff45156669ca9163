// A random engine's state as text (the standard's operator<< form), so that a training state
// file can carry it and a resumed run draw the very same numbers.
#pragma once

#include <random>
#include <string>

namespace csi::core {

std::string RandomStateText(const std::mt19937_64& engine);
// FormatError naming `what` when the text is not such a state.
std::mt19937_64 RandomStateFromText(const std::string& text, const std::string& what);

}  // namespace csi::core
