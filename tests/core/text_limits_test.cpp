// The guards in front of recursive parsers: nesting depth and JSON parsing of hostile text.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/json.h"
#include "core/nesting.h"

namespace csi::core {
namespace {

TEST(Nesting, BracketsCountTheDeepestLevel) {
  EXPECT_EQ(BracketDepth("", '{', '}'), 0);
  EXPECT_EQ(BracketDepth("ROOT Hips { JOINT A { End Site { } } JOINT B { } }", '{', '}'), 3);
  EXPECT_EQ(BracketDepth("} } {", '{', '}'), 1);  // stray closers do not go below zero
  EXPECT_EQ(BracketDepth(std::string(50000, '{'), '{', '}'), 50000);
}

TEST(Nesting, XmlElementsNotCommentsDeclarationsOrSelfClosing) {
  EXPECT_EQ(XmlElementDepth("<?xml version='1.0'?><!-- <a><b><c> --><robot><link name='a'/></robot>"), 1);
  EXPECT_EQ(XmlElementDepth("<robot><link name='x>y'><visual><geometry><box size='1 1 1'/></geometry></visual>"
                            "</link></robot>"),
            4);
  EXPECT_EQ(XmlElementDepth("<!DOCTYPE robot><a><b/></a><c></c>"), 1);
  std::string deep;
  for (int i = 0; i < 1000; ++i) deep += "<link>";
  EXPECT_EQ(XmlElementDepth(deep), 1000);
}

TEST(Json, ParseErrorsAndDeepNestingAreFormatErrorsNamingTheFile) {
  EXPECT_EQ(ParseJson("{\"a\": [1, {\"b\": 2}]}", "x.json")["a"][1]["b"], 2);
  std::string within(kMaxJsonDepth, '[');
  within += std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(ParseJson(within, "x.json"));
  try {
    ParseJson(std::string(1000000, '[') + std::string(1000000, ']'), "deep.json");
    ADD_FAILURE() << "a million nested brackets were parsed";
  } catch (const FormatError& e) {
    EXPECT_STREQ(e.what(), "deep.json: JSON nested deeper than 64 levels");
  }
  try {
    ParseJson("{\"a\": ", "cut.json");
    ADD_FAILURE() << "a cut file was parsed";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cut.json: not valid JSON (", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace csi::core
