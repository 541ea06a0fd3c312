#include <gtest/gtest.h>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::countWarnings;
using test::describe;

Result<DrawingAnimationFile> read(const std::string& text, Diagnostics& d) {
  return readDrawingAnimations(text, "drawingAnimation.xml", LoadLimits{}, d);
}

TEST(XmlDrawingAnimation, ReadsDrawingsAndExposures) {
  const std::string text =
      "<drawingAnimations version=\"3\">\n"                                              // 1
      " <drawingAnimation name=\"Run\" spritesheet=\"sheet\">\n"                         // 2
      "  <drawing node=\"Arm\" name=\"10\" drwId=\"4\">\n"                               // 3
      "   <drw frame=\"1\" repeat=\"4\" name=\"a.png\" skinId=\"2\"/>\n"                 // 4
      "   <drw frame=\"5.5\" name=\"b.png\" offsetX=\"3\" offsetY=\"4\"/>\n"             // 5
      "   <drw name=\"c.png\"/>\n"                                                       // 6
      "  </drawing>\n"
      " </drawingAnimation>\n"
      " <drawingAnimation name=\"Idle\" spritesheet=\"sheet\"/>\n"                       // 9
      "</drawingAnimations>\n";
  Diagnostics d;
  auto r = read(text, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->file, "drawingAnimation.xml");
  EXPECT_EQ(r->version, 3);
  ASSERT_EQ(r->drawingAnimations.size(), 2u);
  const DrawingAnimationDoc& run = r->drawingAnimations[0];
  EXPECT_EQ(run.name, "Run");
  EXPECT_EQ(run.spriteSheet, "sheet");
  EXPECT_EQ(run.line, 2u);
  ASSERT_EQ(run.drawings.size(), 1u);
  const DrawingDoc& arm = run.drawings[0];
  EXPECT_EQ(arm.node, "Arm");
  EXPECT_EQ(arm.name, "10");
  EXPECT_EQ(arm.drwId, 4);
  EXPECT_EQ(arm.line, 3u);
  ASSERT_EQ(arm.drws.size(), 3u);
  EXPECT_EQ(arm.drws[0].name, "a.png");
  EXPECT_EQ(arm.drws[0].frame, 1);
  EXPECT_EQ(arm.drws[0].repeat, 4);
  EXPECT_EQ(arm.drws[0].skinId, 2);
  EXPECT_EQ(arm.drws[0].line, 4u);
  EXPECT_EQ(arm.drws[1].frame, 5.5);
  EXPECT_EQ(arm.drws[1].repeat, 1);  // old exports omit repeat
  EXPECT_FALSE(arm.drws[1].skinId.has_value());
  EXPECT_EQ(arm.drws[2].frame, 1);   // default frame
  EXPECT_EQ(arm.drws[2].line, 6u);
  EXPECT_EQ(r->drawingAnimations[1].line, 9u);
}

TEST(XmlDrawingAnimation, MissingSpriteSheetIsNulloptAndWarned) {
  Diagnostics d;
  auto r = read("<drawingAnimations>\n<drawingAnimation name=\"x\"/>\n</drawingAnimations>", d);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->drawingAnimations[0].spriteSheet.has_value());
  ASSERT_EQ(d.size(), 1u) << describe(d);
  EXPECT_NE(d[0].message.find("spritesheet"), std::string::npos);
  EXPECT_EQ(d[0].where.line, 2u);
}

TEST(XmlDrawingAnimation, DrwWithoutNameIsSkippedAndEmptyDrawingWarned) {
  Diagnostics d;
  auto r = read(
      "<drawingAnimations>\n<drawingAnimation name=\"x\" spritesheet=\"s\">\n"
      "<drawing node=\"n\">\n<drw frame=\"3\"/>\n</drawing>\n<drawing node=\"m\"/>\n"
      "</drawingAnimation>\n</drawingAnimations>",
      d);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->drawingAnimations[0].drawings.size(), 2u);
  EXPECT_TRUE(r->drawingAnimations[0].drawings[0].drws.empty());
  ASSERT_EQ(d.size(), 3u) << describe(d);
  EXPECT_NE(d[0].message.find("no 'name'"), std::string::npos);
  EXPECT_EQ(d[0].where.line, 4u);
  EXPECT_NE(d[1].message.find("empty drawing"), std::string::npos);
  EXPECT_EQ(d[1].where.line, 3u);
  EXPECT_NE(d[2].message.find("empty drawing"), std::string::npos);
  EXPECT_EQ(d[2].where.line, 6u);
}

TEST(XmlDrawingAnimation, UnknownThingsWarn) {
  Diagnostics d;
  auto r = read(
      "<drawingAnimations>\n<drawingAnimation name=\"x\" spritesheet=\"s\" fps=\"1\">\n"
      "<drawing node=\"n\">\n<drw name=\"a\" tint=\"red\"/>\n<cel/>\n</drawing>\n<layer/>\n"
      "</drawingAnimation>\n</drawingAnimations>",
      d);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(d.size(), 4u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'fps' on <drawingAnimation> ignored");
  EXPECT_EQ(d[1].message, "unknown attribute 'tint' on <drw> ignored");
  EXPECT_EQ(d[1].where.line, 4u);
  EXPECT_EQ(d[2].message, "unknown element <cel> ignored");
  EXPECT_EQ(d[3].message, "unknown element <layer> ignored");
  EXPECT_EQ(d[3].where.line, 7u);
}

TEST(XmlDrawingAnimation, Errors) {
  const std::string head = "<drawingAnimations>\n<drawingAnimation name=\"x\" spritesheet=\"s\">\n"
                           "<drawing node=\"n\">\n";
  const std::string tail = "\n</drawing>\n</drawingAnimation>\n</drawingAnimations>";
  Diagnostics d;
  auto huge = read(head + "<drw name=\"a\" repeat=\"1e12\"/>" + tail, d);
  HRT_EXPECT_ERROR(huge, "drawingAnimation.xml", 4, "attribute 'repeat' of <drw>");
  auto frame = read(head + "<drw name=\"a\" frame=\"-2000000\"/>" + tail, d);
  HRT_EXPECT_ERROR(frame, "drawingAnimation.xml", 4, "attribute 'frame' of <drw>");
  auto text = read(head + "<drw name=\"a\" frame=\"one\"/>" + tail, d);
  HRT_EXPECT_ERROR(text, "drawingAnimation.xml", 4, "is not a finite number: 'one'");
  auto nan = read(head + "<drw name=\"a\" repeat=\"nan\"/>" + tail, d);
  HRT_EXPECT_ERROR(nan, "drawingAnimation.xml", 4, "'repeat'");
  auto skin = read(head + "<drw name=\"a\" skinId=\"1.5\"/>" + tail, d);
  HRT_EXPECT_ERROR(skin, "drawingAnimation.xml", 4, "'skinId'");
  auto root = read("<drawingAnimation/>", d);
  HRT_EXPECT_ERROR(root, "drawingAnimation.xml", 1, "expected <drawingAnimations>");
}

}  // namespace
}  // namespace hrt::xml
