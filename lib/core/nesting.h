// How deep a text nests, measured before a recursive parser sees it: assimp's BVH reader and
// tinyxml (inside urdfdom) recurse once per level, so a file nesting 50 000 joints or 100 000
// elements overflows the stack instead of failing with a message. Readers compare these
// depths against a limit no real file comes near and refuse the file first.
#pragma once

#include <string>

namespace csi::core {

// Far beyond any skeleton (CMU: 8 levels, Mixamo: 12) or robot description (about 10).
constexpr int kMaxTextNesting = 256;

// The deepest nesting of `open` ... `close` pairs (BVH's joint braces).
int BracketDepth(const std::string& text, char open, char close);

// The deepest element nesting of an XML text: comments, processing instructions, declarations
// and self-closing elements do not nest; quoted attribute values may hold '>'.
int XmlElementDepth(const std::string& xml);

}  // namespace csi::core
