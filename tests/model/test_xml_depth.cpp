// SPDX-License-Identifier: BSD-3-Clause
// The nesting bound checked before the XML parsers run: the depth scanner against hand-counted
// documents (comments, CDATA, declarations, quoted '>' and self-closing tags), and a URDF nested
// 100,000 levels deep refused with one line instead of exhausting the parser's stack.
#include <gtest/gtest.h>

#include <string>

#include "sinew/detail/xml_depth.hpp"
#include "sinew/error.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew {
namespace {

TEST(XmlDepth, CountsElementsOnly) {
  using detail::xml_nesting_depth;
  EXPECT_EQ(xml_nesting_depth("<a><b><c/></b></a>", 100), 2u);
  EXPECT_EQ(xml_nesting_depth("<?xml version=\"1.0\"?><!DOCTYPE r><a><!-- <x><y><z> --><b/></a>", 100), 1u);
  EXPECT_EQ(xml_nesting_depth("<a><![CDATA[<x><y>]]><b attr=\"1 > 0 <c>\"><c/></b></a>", 100), 2u);
  EXPECT_EQ(xml_nesting_depth("<a></a><b><c></c></b>", 100), 2u);
  std::string deep;
  for (int i = 0; i < 1000; ++i) deep += "<x>";
  EXPECT_EQ(xml_nesting_depth(deep, 64), 65u) << "stops past the bound";
  EXPECT_EQ(xml_nesting_depth(deep, 5000), 1000u);
}

TEST(XmlDepth, ADeeplyNestedUrdfIsRefusedWithOneLine) {
  std::string xml = "<robot name=\"r\"><link name=\"a\"/>";
  for (int i = 0; i < 100000; ++i) xml += "<x>";
  for (int i = 0; i < 100000; ++i) xml += "</x>";
  xml += "</robot>";
  try {
    load_urdf_string(xml, {}, "deep.urdf");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than 64 levels"), std::string::npos) << e.what();
  }
  // a normal document with a comment holding angle brackets still loads
  const Model m = load_urdf_string("<robot name=\"r\"><!-- <a><b><c> --><link name=\"base\"/></robot>", {}, "ok.urdf");
  EXPECT_EQ(m.name, "r");
}

}  // namespace
}  // namespace sinew
