#include <gtest/gtest.h>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::countWarnings;
using test::describe;

Result<SkeletonFile> read(const std::string& text, Diagnostics& d, const LoadLimits& limits = {}) {
  return readSkeletons(text, "skeleton.xml", limits, d);
}

TEST(XmlSkeleton, ReadsNodesAndLinksAsWritten) {
  const std::string text =
      "<skeletons version=\"3\" tgspath=\"a/b.tgs\">\n"       // 1
      " <skeleton name=\"Top\">\n"                             // 2
      "  <nodes>\n"                                            // 3
      "   <peg id=\"0\" name=\"P\"/>\n"                        // 4
      "   <read id=\"1\" name=\"R\" visible=\"false\"/>\n"     // 5
      "   <read name=\"R2\" visible=\"true\"/>\n"              // 6
      "   <bone id=\"3\" name=\"B\"/>\n"                       // 7
      "   <cutter id=\"4\" name=\"C\"/>\n"                     // 8
      "   <inverseCutter id=\"5\" name=\"IC\"/>\n"             // 9
      "   <matte id=\"6\" name=\"M\"/>\n"                      // 10
      "   <deform id=\"7\" name=\"D\"/>\n"                     // 11
      "   <deformRoot id=\"8\" name=\"DR\"/>\n"                // 12
      "  </nodes>\n"                                           // 13
      "  <links>\n"                                            // 14
      "   <link in=\"Top\" out=\"0\" port=\"0\"/>\n"           // 15
      "   <link in=\"0\" out=\"1\"/>\n"                        // 16
      "  </links>\n"
      " </skeleton>\n"
      " <skeleton name=\"Other\"/>\n"                          // 19
      "</skeletons>\n";
  Diagnostics d;
  auto r = read(text, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->file, "skeleton.xml");
  EXPECT_EQ(r->version, 3);
  EXPECT_EQ(r->tgsPath, "a/b.tgs");
  ASSERT_EQ(r->skeletons.size(), 2u);
  const SkeletonDoc& s = r->skeletons[0];
  EXPECT_EQ(s.name, "Top");
  EXPECT_EQ(s.line, 2u);
  ASSERT_EQ(s.nodes.size(), 9u);
  const char* tags[] = {"peg",    "read",  "read",   "bone",      "cutter",
                        "inverseCutter", "matte", "deform", "deformRoot"};
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    EXPECT_EQ(s.nodes[i].tag, tags[i]);
    EXPECT_EQ(s.nodes[i].line, 4u + i);
  }
  EXPECT_EQ(s.nodes[0].id, "0");
  EXPECT_EQ(s.nodes[0].name, "P");
  EXPECT_FALSE(s.nodes[0].visible.has_value());
  EXPECT_EQ(s.nodes[1].visible, false);
  EXPECT_EQ(s.nodes[2].visible, true);
  EXPECT_FALSE(s.nodes[2].id.has_value());  // oldest exports: identity is the name
  ASSERT_EQ(s.links.size(), 2u);
  EXPECT_EQ(s.links[0].in, "Top");
  EXPECT_EQ(s.links[0].out, "0");
  EXPECT_EQ(s.links[0].port, 0);
  EXPECT_EQ(s.links[0].line, 15u);
  EXPECT_FALSE(s.links[1].port.has_value());
  EXPECT_EQ(r->skeletons[1].name, "Other");
  EXPECT_EQ(r->skeletons[1].line, 19u);
  EXPECT_TRUE(r->skeletons[1].nodes.empty());
}

TEST(XmlSkeleton, NoVersionNoTgsPath) {
  Diagnostics d;
  auto r = read("<skeletons><skeleton name=\"a\"/></skeletons>", d);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->version, 0);
  EXPECT_FALSE(r->tgsPath.has_value());
}

TEST(XmlSkeleton, UnknownNodeTagIsKeptAndWarned) {
  Diagnostics d;
  auto r = read(
      "<skeletons>\n<skeleton name=\"a\">\n<nodes>\n<kinematic id=\"0\" name=\"K\"/>\n"
      "<peg id=\"1\" name=\"P\"/>\n</nodes>\n</skeleton>\n</skeletons>",
      d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(r->skeletons[0].nodes.size(), 2u);
  EXPECT_EQ(r->skeletons[0].nodes[0].tag, "kinematic");
  EXPECT_EQ(r->skeletons[0].nodes[0].name, "K");
  ASSERT_EQ(d.size(), 1u) << describe(d);
  EXPECT_NE(d[0].message.find("<kinematic>"), std::string::npos);
  EXPECT_EQ(d[0].where.line, 4u);
}

TEST(XmlSkeleton, UnknownAttributesAndElementsWarn) {
  Diagnostics d;
  auto r = read(
      "<skeletons>\n<skeleton name=\"a\" colour=\"x\">\n<nodes>\n<peg name=\"p\" visible=\"true\"/>\n"
      "</nodes>\n<links>\n<link in=\"a\" out=\"p\" weight=\"2\"/>\n<chain/>\n</links>\n"
      "<extras/>\n</skeleton>\n</skeletons>",
      d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(d.size(), 5u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'colour' on <skeleton> ignored");
  EXPECT_EQ(d[1].message, "unknown attribute 'visible' on <peg> ignored");
  EXPECT_EQ(d[1].where.line, 4u);
  EXPECT_EQ(d[2].message, "unknown attribute 'weight' on <link> ignored");
  EXPECT_EQ(d[2].where.line, 7u);
  EXPECT_EQ(d[3].message, "unknown element <chain> ignored");
  EXPECT_EQ(d[4].message, "unknown element <extras> ignored");
  EXPECT_EQ(d[4].where.line, 10u);
}

TEST(XmlSkeleton, OddVisibleValueWarnsAndStaysUnset) {
  Diagnostics d;
  auto r = read("<skeletons><skeleton><nodes><read name=\"r\" visible=\"yes\"/></nodes>"
                "</skeleton></skeletons>",
                d);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->skeletons[0].nodes[0].visible.has_value());
  EXPECT_EQ(countWarnings(d, "'visible'"), 1) << describe(d);
}

TEST(XmlSkeleton, Errors) {
  Diagnostics d;
  auto root = read("<stages/>", d);
  HRT_EXPECT_ERROR(root, "skeleton.xml", 1, "expected <skeletons>");
  auto port = read("<skeletons>\n<skeleton>\n<links>\n<link in=\"a\" out=\"b\" port=\"one\"/>\n"
                   "</links>\n</skeleton>\n</skeletons>",
                   d);
  HRT_EXPECT_ERROR(port, "skeleton.xml", 4, "attribute 'port' of <link> is not a 32-bit integer: 'one'");
  auto bigPort = read("<skeletons>\n<skeleton>\n<links>\n<link port=\"99999999999\"/>\n"
                      "</links>\n</skeleton>\n</skeletons>",
                      d);
  HRT_EXPECT_ERROR(bigPort, "skeleton.xml", 4, "'port'");
}

TEST(XmlSkeleton, TooManyNodesIsAnError) {
  LoadLimits limits;
  limits.maxNodesPerSkeleton = 3;
  std::string text = "<skeletons>\n<skeleton name=\"big\">\n<nodes>\n";
  for (int i = 0; i < 4; ++i) text += "<peg id=\"" + std::to_string(i) + "\" name=\"p\"/>\n";
  text += "</nodes>\n</skeleton>\n</skeletons>\n";
  Diagnostics d;
  auto r = read(text, d, limits);
  HRT_EXPECT_ERROR(r, "skeleton.xml", 7, "more than 3 nodes");
  // Exactly the limit is fine, and the count is per skeleton.
  std::string fine = "<skeletons>";
  for (int s = 0; s < 2; ++s) fine += "<skeleton><nodes><peg/><peg/><peg/></nodes></skeleton>";
  fine += "</skeletons>";
  EXPECT_TRUE(read(fine, d, limits).ok());
}

}  // namespace
}  // namespace hrt::xml
