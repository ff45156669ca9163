#include "core/nesting.h"

#include <algorithm>

namespace csi::core {

int BracketDepth(const std::string& text, char open, char close) {
  int depth = 0, deepest = 0;
  for (char c : text) {
    if (c == open) deepest = std::max(deepest, ++depth);
    if (c == close) depth = std::max(0, depth - 1);
  }
  return deepest;
}

int XmlElementDepth(const std::string& xml) {
  int depth = 0, deepest = 0;
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {  // a comment ends at -->, whatever it holds
      i = xml.find("-->", i + 4);
      if (i == std::string::npos) break;
      i += 3;
      continue;
    }
    const char kind = i + 1 < xml.size() ? xml[i + 1] : '\0';
    // The tag's end: the first '>' outside quotes.
    size_t end = i + 1;
    char quote = '\0';
    for (; end < xml.size(); ++end) {
      const char c = xml[end];
      if (quote) {
        if (c == quote) quote = '\0';
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (end >= xml.size()) break;
    if (kind == '/') {
      depth = std::max(0, depth - 1);
    } else if (kind != '?' && kind != '!' && xml[end - 1] != '/') {
      deepest = std::max(deepest, ++depth);
    }
    i = end + 1;
  }
  return deepest;
}

}  // namespace csi::core
