#include <gtest/gtest.h>

#include <cmath>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::countWarnings;
using test::describe;

Result<AnimationFile> read(const std::string& text, Diagnostics& d, const LoadLimits& limits = {}) {
  return readAnimations(text, "animation.xml", limits, d);
}

// An animation wrapping `body`, which starts on line 3.
std::string wrap(const std::string& body) {
  return "<animations>\n<animation name=\"a\">\n" + body + "\n</animation>\n</animations>\n";
}

TEST(XmlAnimation, SectionsInFileOrderWithLinksAndCurves) {
  const std::string text =
      "<animations version=\"1\">\n"                                                      // 1
      " <animation name=\"Run\">\n"                                                       // 2
      "  <attrlinks>\n"                                                                   // 3
      "   <attrlink node=\"N\" attr=\"position.x\" timedvalue=\"TV1\"/>\n"                // 4
      "   <attrlink node=\"N\" attr=\"scale.x\" value=\" 1.5 \"/>\n"                      // 5
      "  </attrlinks>\n"                                                                  // 6
      "  <timedvalues>\n"                                                                 // 7
      "   <bezier name=\"TV1\">\n"                                                        // 8
      "    <pt x=\"1\" y=\"2\" lx=\"0.5\" ly=\"2\" rx=\"1.5\" ry=\"3\" constSeg=\"true\"/>\n"  // 9
      "    <pt x=\"10\" y=\"-4e2\" constSeg=\"TRUE\"/>\n"                                 // 10
      "   </bezier>\n"                                                                    // 11
      "   <linear name=\"L\"><pt x=\"1\" y=\"7\"/><pt/></linear>\n"                       // 12
      "   <catmull name=\"C\" scaleX=\"60\"><pt x=\"-1\" y=\"2\" z=\"3\" lockedInTime=\"1\""
      " tension=\"0.5\" continuity=\"-0.5\" bias=\"0.25\"/><pt/></catmull>\n"             // 13
      "   <pivot name=\"P\"><pt x=\"4\" y=\"5\" z=\"6\" start=\"1\"/><pt/></pivot>\n"      // 14
      "  </timedvalues>\n"                                                                // 15
      "  <attrlinks>\n"                                                                   // 16
      "   <attrlink node=\"M\" attr=\"skew\" value=\"0\"/>\n"                             // 17
      "  </attrlinks>\n"
      " </animation>\n"
      "</animations>\n";
  Diagnostics d;
  auto r = read(text, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->file, "animation.xml");
  EXPECT_EQ(r->version, 1);
  ASSERT_EQ(r->animations.size(), 1u);
  const AnimationDoc& a = r->animations[0];
  EXPECT_EQ(a.name, "Run");
  EXPECT_EQ(a.line, 2u);
  ASSERT_EQ(a.sections.size(), 3u);
  EXPECT_EQ(a.sections[0].kind, AnimationSection::Kind::AttrLinks);
  EXPECT_EQ(a.sections[0].line, 3u);
  EXPECT_EQ(a.sections[1].kind, AnimationSection::Kind::TimedValues);
  EXPECT_EQ(a.sections[1].line, 7u);
  EXPECT_EQ(a.sections[2].kind, AnimationSection::Kind::AttrLinks);
  EXPECT_EQ(a.sections[2].line, 16u);

  const auto& links = a.sections[0].attrLinks;
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].node, "N");
  EXPECT_EQ(links[0].attr, "position.x");
  EXPECT_EQ(links[0].timedValue, "TV1");
  EXPECT_FALSE(links[0].value.has_value());
  EXPECT_EQ(links[0].line, 4u);
  EXPECT_FALSE(links[1].timedValue.has_value());
  EXPECT_EQ(links[1].value, 1.5);
  EXPECT_EQ(a.sections[2].attrLinks.at(0).line, 17u);

  const auto& curves = a.sections[1].timedValues;
  ASSERT_EQ(curves.size(), 4u);
  const TimedValueDoc& bz = curves[0];
  EXPECT_EQ(bz.kind, CurveKind::Bezier);
  EXPECT_EQ(bz.name, "TV1");
  EXPECT_EQ(bz.line, 8u);
  ASSERT_EQ(bz.points.size(), 2u);
  EXPECT_EQ(bz.points[0].x, 1);
  EXPECT_EQ(bz.points[0].y, 2);
  EXPECT_EQ(bz.points[0].lx, 0.5);
  EXPECT_EQ(bz.points[0].ly, 2);
  EXPECT_EQ(bz.points[0].rx, 1.5);
  EXPECT_EQ(bz.points[0].ry, 3);
  EXPECT_TRUE(bz.points[0].constSeg);
  EXPECT_EQ(bz.points[0].line, 9u);
  EXPECT_EQ(bz.points[1].y, -400);
  EXPECT_EQ(bz.points[1].lx, 0);  // missing handles default to 0
  EXPECT_FALSE(bz.points[1].constSeg);  // only the exact string "true"
  EXPECT_EQ(bz.points[1].line, 10u);

  const TimedValueDoc& lin = curves[1];
  EXPECT_EQ(lin.kind, CurveKind::Linear);
  ASSERT_EQ(lin.points.size(), 2u);
  EXPECT_EQ(lin.points[0].y, 7);
  EXPECT_EQ(lin.points[1].x, 0);
  EXPECT_EQ(lin.points[1].y, 0);

  const TimedValueDoc& cm = curves[2];
  EXPECT_EQ(cm.kind, CurveKind::Catmull);
  EXPECT_EQ(cm.scaleX, 60);
  EXPECT_EQ(cm.scaleY, 1);  // catmull scales default to 1
  EXPECT_EQ(cm.scaleZ, 1);
  ASSERT_EQ(cm.points.size(), 2u);
  EXPECT_EQ(cm.points[0].x, -1);
  EXPECT_EQ(cm.points[0].z, 3);
  EXPECT_EQ(cm.points[0].lockedInTime, 1);
  EXPECT_EQ(cm.points[0].tension, 0.5);
  EXPECT_EQ(cm.points[0].continuity, -0.5);
  EXPECT_EQ(cm.points[0].bias, 0.25);
  EXPECT_EQ(cm.points[1].lockedInTime, -1);  // default -1
  EXPECT_EQ(cm.points[1].tension, 0);

  const TimedValueDoc& pv = curves[3];
  EXPECT_EQ(pv.kind, CurveKind::Pivot);
  EXPECT_EQ(pv.scaleX, 1);
  ASSERT_EQ(pv.points.size(), 2u);
  EXPECT_EQ(pv.points[0].start, 1);
  EXPECT_EQ(pv.points[0].z, 6);
  EXPECT_EQ(pv.points[1].start, -1);  // default -1
}

TEST(XmlAnimation, PointsKeepFileOrder) {
  Diagnostics d;
  auto r = read(wrap("<timedvalues><linear name=\"L\"><pt x=\"5\" y=\"1\"/><pt x=\"2\" y=\"2\"/>"
                     "<pt x=\"9\" y=\"3\"/></linear></timedvalues>"),
                d);
  ASSERT_TRUE(r.ok());
  const auto& pts = r->animations[0].sections[0].timedValues[0].points;
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].x, 5);
  EXPECT_EQ(pts[1].x, 2);
  EXPECT_EQ(pts[2].x, 9);
}

TEST(XmlAnimation, AttrLinkWithoutValueOrTimedValueWarns) {
  Diagnostics d;
  auto r = read(wrap("<attrlinks>\n<attrlink node=\"n\" attr=\"skew\"/>\n</attrlinks>"), d);
  ASSERT_TRUE(r.ok());
  const AttrLinkDoc& link = r->animations[0].sections[0].attrLinks[0];
  EXPECT_FALSE(link.value.has_value());
  EXPECT_FALSE(link.timedValue.has_value());
  ASSERT_EQ(d.size(), 1u) << describe(d);
  EXPECT_EQ(d[0].message, "attrlink has neither value nor timedvalue");
  EXPECT_EQ(d[0].where.line, 4u);
}

TEST(XmlAnimation, UnknownTagsAndAttributesWarn) {
  Diagnostics d;
  auto r = read(wrap("<attrlinks>\n<attrlink node=\"n\" attr=\"skew\" value=\"1\" ease=\"in\"/>\n"
                     "<note/>\n</attrlinks>\n<timedvalues>\n<spline name=\"s\"/>\n"
                     "<linear name=\"l\"><pt x=\"1\" y=\"1\" z=\"3\"/><knot/></linear>\n"
                     "</timedvalues>\n<events/>"),
                d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(d.size(), 6u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'ease' on <attrlink> ignored");
  EXPECT_EQ(d[0].where.line, 4u);
  EXPECT_EQ(d[1].message, "unknown element <note> ignored");
  EXPECT_EQ(d[2].message, "unknown element <spline> ignored");
  EXPECT_EQ(d[2].where.line, 8u);
  EXPECT_EQ(d[3].message, "unknown attribute 'z' on <pt> ignored");
  EXPECT_EQ(d[4].message, "unknown element <knot> ignored");
  EXPECT_EQ(d[5].message, "unknown element <events> ignored");
  // The unknown curve is not a section entry; the known one is.
  EXPECT_EQ(r->animations[0].sections.size(), 2u);
  EXPECT_EQ(r->animations[0].sections[1].timedValues.size(), 1u);
}

TEST(XmlAnimation, NonFiniteNumbersAreErrors) {
  for (const char* bad : {"abc", "nan", "NaN", "inf", "-inf", "infinity", "1e999", "", " ", "1,5",
                          "0x10", "1.2.3", "--1", "1e", "+"}) {
    Diagnostics d;
    auto r = read(wrap("<timedvalues>\n<linear name=\"l\">\n<pt x=\"1\" y=\"" + std::string(bad) +
                       "\"/>\n</linear>\n</timedvalues>"),
                  d);
    HRT_EXPECT_ERROR(r, "animation.xml", 5,
                     "attribute 'y' of <pt> is not a finite number: '" + std::string(bad) + "'");
  }
  Diagnostics d;
  auto value = read(wrap("<attrlinks>\n<attrlink node=\"n\" attr=\"skew\" value=\"NaN\"/>\n"
                         "</attrlinks>"),
                    d);
  HRT_EXPECT_ERROR(value, "animation.xml", 4, "attribute 'value' of <attrlink>");
  auto scale = read(wrap("<timedvalues>\n<catmull name=\"c\" scaleZ=\"inf\"/>\n</timedvalues>"), d);
  HRT_EXPECT_ERROR(scale, "animation.xml", 4, "'scaleZ'");
}

TEST(XmlAnimation, AcceptedNumberSpellings) {
  const std::pair<const char*, double> cases[] = {
      {"1", 1},     {" 2 ", 2},  {"-3.5", -3.5}, {"+4", 4},      {".5", 0.5},
      {"-.25", -0.25}, {"1e3", 1000}, {"1E-2", 0.01}, {"1e-400", 0}, {"\t7\n", 7}};
  for (const auto& [text, expected] : cases) {
    Diagnostics d;
    auto r = read(wrap("<timedvalues><linear name=\"l\"><pt y=\"" + std::string(text) +
                       "\"/></linear></timedvalues>"),
                  d);
    ASSERT_TRUE(r.ok()) << text << ": " << r.error().toString();
    EXPECT_DOUBLE_EQ(r->animations[0].sections[0].timedValues[0].points[0].y, expected) << text;
  }
}

TEST(XmlAnimation, FrameAxisValuesAreBounded) {
  struct Case {
    const char* curve;
    const char* attr;
  };
  for (const Case c : {Case{"bezier", "x"}, Case{"bezier", "lx"}, Case{"bezier", "rx"},
                       Case{"linear", "x"}, Case{"catmull", "lockedInTime"},
                       Case{"pivot", "start"}}) {
    Diagnostics d;
    const std::string body = std::string("<timedvalues>\n<") + c.curve + " name=\"c\">\n<pt " +
                             c.attr + "=\"-1e12\"/>\n</" + c.curve + ">\n</timedvalues>";
    auto r = read(wrap(body), d);
    HRT_EXPECT_ERROR(r, "animation.xml", 5, std::string("attribute '") + c.attr + "'");
    EXPECT_NE(r.error().message.find("frame limit"), std::string::npos) << r.error().message;
  }
  // Catmull and pivot x are positions, not frames: large values are fine.
  Diagnostics d;
  auto r = read(wrap("<timedvalues><pivot name=\"p\"><pt x=\"1e12\"/></pivot></timedvalues>"), d);
  EXPECT_TRUE(r.ok());
  // The limit itself is allowed.
  auto atLimit = read(wrap("<timedvalues><linear name=\"l\"><pt x=\"1000000\"/></linear>"
                           "</timedvalues>"),
                      d);
  EXPECT_TRUE(atLimit.ok());
}

TEST(XmlAnimation, CurveWithTooManyPointsIsAnError) {
  // 1,000,001 points against the default limit of 1,000,000; one point per line.
  const uint32_t limit = LoadLimits{}.maxPointsPerCurve;
  std::string text = "<animations>\n<animation name=\"a\">\n<timedvalues>\n<linear name=\"big\">\n";
  text.reserve(text.size() + (static_cast<size_t>(limit) + 1) * 12 + 64);
  for (uint32_t i = 0; i <= limit; ++i) text += "<pt x=\"1\"/>\n";
  text += "</linear>\n</timedvalues>\n</animation>\n</animations>\n";
  Diagnostics d;
  auto r = read(text, d);
  HRT_EXPECT_ERROR(r, "animation.xml", 5 + limit, "curve 'big' has more than 1000000 points");
}

TEST(XmlAnimation, TooManyCurvesInAFileIsAnError) {
  LoadLimits limits;
  limits.maxCurves = 2;
  // The count is per file, across animations and sections.
  const std::string text =
      "<animations>\n<animation name=\"a\">\n<timedvalues>\n<linear name=\"1\"/>\n</timedvalues>\n"
      "<timedvalues>\n<linear name=\"2\"/>\n</timedvalues>\n</animation>\n<animation name=\"b\">\n"
      "<timedvalues>\n<pivot name=\"3\"/>\n</timedvalues>\n</animation>\n</animations>\n";
  Diagnostics d;
  auto r = read(text, d, limits);
  HRT_EXPECT_ERROR(r, "animation.xml", 12, "more than 2 timed values");
}

TEST(XmlAnimation, WrongRoot) {
  Diagnostics d;
  auto r = read("<animation/>", d);
  HRT_EXPECT_ERROR(r, "animation.xml", 1, "root element is <animation>, expected <animations>");
}

}  // namespace
}  // namespace hrt::xml
