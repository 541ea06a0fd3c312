#include <gtest/gtest.h>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::countWarnings;
using test::describe;

Result<StageFile> read(const std::string& text, Diagnostics& d) {
  return readStage(text, "stage.xml", LoadLimits{}, d);
}

TEST(XmlStage, ReadsClipsInFileOrderWithEveryChild) {
  const std::string text =
      "<stages version=\"1\">\n"                                                        // 1
      " <stage name=\"Run\" unitWidth=\"2\" unitHeight=\"3\" resolutionWidth=\"1920\""   //
      " resolutionHeight=\"1080\">\n"                                                    // 2
      "  <play name=\"Top\" skeleton=\"S\" animation=\"A\" drawingAnimation=\"D\""       //
      " framerate=\"24\" markerLength=\"5\"/>\n"                                         // 3
      "  <sound name=\"boom.wav\" time=\"-3\"/>\n"                                       // 4
      "  <sound name=\"tick.wav\"/>\n"                                                   // 5
      "  <anchor node=\"Hand\" play=\"Top\"/>\n"                                         // 6
      "  <meta name=\"k\" value=\"v\" node=\"N\" play=\"Top\"/>\n"                       // 7
      "  <skin skinId=\"2\" name=\"Glasses\"/>\n"                                        // 8
      "  <group groupId=\"1\" name=\"Eyes\"/>\n"                                         // 9
      "  <node groupId=\"1\" skinId=\"0,3, 4\" name=\"Eye\" drwId=\"7\"/>\n"             // 10
      "  <node name=\"Bare\"/>\n"                                                        // 11
      " </stage>\n"                                                                      // 12
      " <props name=\"Run_Props\">\n"                                                    // 13
      "  <prop name=\"P\" skeleton=\"PS\" animation=\"PA\" drawingAnimation=\"PD\"/>\n"  // 14
      " </props>\n"
      " <stage name=\"Idle\">\n"                                                         // 16
      "  <play skeleton=\"S\" animation=\"B\" drawingAnimation=\"E\"/>\n"                // 17
      " </stage>\n"
      "</stages>\n";
  Diagnostics d;
  auto r = read(text, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->file, "stage.xml");
  EXPECT_EQ(r->version, 1);
  ASSERT_EQ(r->clips.size(), 3u);

  const ClipDoc& run = r->clips[0];
  EXPECT_EQ(run.kind, ClipKind::Stage);
  EXPECT_EQ(run.name, "Run");
  EXPECT_EQ(run.line, 2u);
  EXPECT_EQ(run.unitWidth, 2.0);
  EXPECT_EQ(run.unitHeight, 3.0);
  EXPECT_EQ(run.resolutionWidth, 1920.0);
  EXPECT_EQ(run.resolutionHeight, 1080.0);
  ASSERT_EQ(run.plays.size(), 1u);
  EXPECT_EQ(run.plays[0].name, "Top");
  EXPECT_EQ(run.plays[0].skeleton, "S");
  EXPECT_EQ(run.plays[0].animation, "A");
  EXPECT_EQ(run.plays[0].drawingAnimation, "D");
  EXPECT_EQ(run.plays[0].framerate, 24.0);
  EXPECT_EQ(run.plays[0].markerLength, 5.0);
  EXPECT_EQ(run.plays[0].line, 3u);
  ASSERT_EQ(run.sounds.size(), 2u);
  EXPECT_EQ(run.sounds[0].name, "boom.wav");
  EXPECT_EQ(run.sounds[0].time, -3.0);
  EXPECT_EQ(run.sounds[0].line, 4u);
  EXPECT_EQ(run.sounds[1].time, 1.0);  // SDK default
  ASSERT_EQ(run.anchors.size(), 1u);
  EXPECT_EQ(run.anchors[0].node, "Hand");
  EXPECT_EQ(run.anchors[0].play, "Top");
  EXPECT_EQ(run.anchors[0].line, 6u);
  ASSERT_EQ(run.metas.size(), 1u);
  EXPECT_EQ(run.metas[0].name, "k");
  EXPECT_EQ(run.metas[0].value, "v");
  EXPECT_EQ(run.metas[0].node, "N");
  EXPECT_EQ(run.metas[0].play, "Top");
  ASSERT_EQ(run.skins.size(), 1u);
  EXPECT_EQ(run.skins[0].id, 2);
  EXPECT_EQ(run.skins[0].name, "Glasses");
  EXPECT_EQ(run.skins[0].line, 8u);
  ASSERT_EQ(run.groups.size(), 1u);
  EXPECT_EQ(run.groups[0].id, 1);
  EXPECT_EQ(run.groups[0].name, "Eyes");
  ASSERT_EQ(run.nodes.size(), 2u);
  EXPECT_EQ(run.nodes[0].name, "Eye");
  EXPECT_EQ(run.nodes[0].groupId, 1);
  EXPECT_EQ(run.nodes[0].skinIds, (std::vector<int32_t>{0, 3, 4}));
  EXPECT_EQ(run.nodes[0].drwId, 7);
  EXPECT_EQ(run.nodes[0].line, 10u);
  EXPECT_EQ(run.nodes[1].groupId, 0);
  EXPECT_TRUE(run.nodes[1].skinIds.empty());
  EXPECT_EQ(run.nodes[1].drwId, -1);

  const ClipDoc& props = r->clips[1];
  EXPECT_EQ(props.kind, ClipKind::Props);
  EXPECT_EQ(props.name, "Run_Props");
  EXPECT_EQ(props.line, 13u);
  ASSERT_EQ(props.plays.size(), 1u);  // only its own <prop>, never the next stage's play
  EXPECT_EQ(props.plays[0].name, "P");
  EXPECT_EQ(props.plays[0].skeleton, "PS");
  EXPECT_EQ(props.plays[0].line, 14u);

  const ClipDoc& idle = r->clips[2];
  EXPECT_EQ(idle.kind, ClipKind::Stage);
  EXPECT_EQ(idle.line, 16u);
  ASSERT_EQ(idle.plays.size(), 1u);
  EXPECT_EQ(idle.plays[0].name, "");
  EXPECT_FALSE(idle.plays[0].framerate.has_value());
  EXPECT_FALSE(idle.unitWidth.has_value());
}

TEST(XmlStage, VersionDefaultsToZero) {
  Diagnostics d;
  auto r = read("<stages/>", d);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->version, 0);
  EXPECT_TRUE(r->clips.empty());
}

TEST(XmlStage, PropsNestedInAStageIsItsOwnClipAfterIt) {
  Diagnostics d;
  auto r = read(
      "<stages><stage name=\"A\"><props name=\"AP\"><prop skeleton=\"s\" animation=\"a\""
      " drawingAnimation=\"d\"/></props><play skeleton=\"s\" animation=\"a\""
      " drawingAnimation=\"d\"/></stage></stages>",
      d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(r->clips.size(), 2u);
  EXPECT_EQ(r->clips[0].name, "A");
  EXPECT_EQ(r->clips[0].plays.size(), 1u);
  EXPECT_EQ(r->clips[1].name, "AP");
  EXPECT_EQ(r->clips[1].kind, ClipKind::Props);
  EXPECT_EQ(r->clips[1].plays.size(), 1u);
}

TEST(XmlStage, UnknownElementsAndAttributesWarnWithLine) {
  Diagnostics d;
  auto r = read(
      "<stages>\n<stage name=\"A\" colour=\"red\">\n<camera/>\n"
      "<play skeleton=\"s\" animation=\"a\" drawingAnimation=\"d\" speed=\"2\"/>\n"
      "</stage>\n<widget/>\n</stages>",
      d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(d.size(), 4u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'colour' on <stage> ignored");
  EXPECT_EQ(d[0].where.line, 2u);
  EXPECT_EQ(d[0].where.file, "stage.xml");
  EXPECT_EQ(d[1].message, "unknown element <camera> ignored");
  EXPECT_EQ(d[1].where.line, 3u);
  EXPECT_EQ(d[2].message, "unknown attribute 'speed' on <play> ignored");
  EXPECT_EQ(d[2].where.line, 4u);
  EXPECT_EQ(d[3].message, "unknown element <widget> ignored");
  EXPECT_EQ(d[3].where.line, 6u);
  EXPECT_EQ(d[3].toString(), "stage.xml:6: warning: unknown element <widget> ignored");
}

TEST(XmlStage, MissingPlayReferencesWarn) {
  Diagnostics d;
  auto r = read("<stages><stage name=\"A\"><play name=\"p\"/></stage></stages>", d);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(countWarnings(d, "'skeleton'"), 1) << describe(d);
  EXPECT_EQ(countWarnings(d, "'animation'"), 1);
  EXPECT_EQ(countWarnings(d, "'drawingAnimation'"), 1);
}

TEST(XmlStage, WrongRootIsAnError) {
  Diagnostics d;
  auto r = read("<?xml version=\"1.0\"?>\n\n<skeletons/>", d);
  HRT_EXPECT_ERROR(r, "stage.xml", 3, "root element is <skeletons>, expected <stages>");
}

TEST(XmlStage, MalformedXmlIsAnErrorAtItsLine) {
  Diagnostics d;
  auto r = read("<stages>\n<stage name=\"A\">\n<play name=\"x></stage>\n</stages>", d);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().toString().find("stage.xml:"), std::string::npos);
  EXPECT_NE(r.error().message.find("malformed XML"), std::string::npos);
  auto mismatched = read("<stages>\n<stage>\n</stages>\n", d);
  HRT_EXPECT_ERROR(mismatched, "stage.xml", 3, "malformed XML");
  auto empty = read("", d);
  HRT_EXPECT_ERROR(empty, "stage.xml", 1, "malformed XML");
}

TEST(XmlStage, BadNumbersAreErrors) {
  Diagnostics d;
  auto r = read("<stages>\n<stage>\n<sound name=\"a\" time=\"soon\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(r, "stage.xml", 3, "attribute 'time' of <sound> is not a finite number: 'soon'");
  auto huge = read("<stages>\n<stage>\n<sound name=\"a\" time=\"1e12\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(huge, "stage.xml", 3, "'time'");
  auto version = read("<stages version=\"1.5\"/>", d);
  HRT_EXPECT_ERROR(version, "stage.xml", 1, "attribute 'version' of <stages> is not a 32-bit integer");
  auto rate = read("<stages>\n<stage>\n<play framerate=\"nan\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(rate, "stage.xml", 3, "'framerate'");
  auto unit = read("<stages>\n<stage unitWidth=\"inf\"/>\n</stages>", d);
  HRT_EXPECT_ERROR(unit, "stage.xml", 2, "'unitWidth'");
}

TEST(XmlStage, SkinListMustBeIntegers) {
  Diagnostics d;
  auto r = read("<stages>\n<stage>\n<node name=\"n\" skinId=\"0,,1\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(r, "stage.xml", 3, "skinId");
  auto letters = read("<stages>\n<stage>\n<node name=\"n\" skinId=\"0,a\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(letters, "stage.xml", 3, "'0,a'");
  auto group = read("<stages>\n<stage>\n<group groupId=\"x\"/>\n</stage>\n</stages>", d);
  HRT_EXPECT_ERROR(group, "stage.xml", 3, "'groupId'");
}

TEST(XmlStage, OverlongStringIsAnError) {
  Diagnostics d;
  LoadLimits limits;
  limits.maxStringLength = 16;
  const std::string name(17, 'n');
  auto r = readStage("<stages>\n<stage name=\"" + name + "\"/>\n</stages>", "s.xml", limits, d);
  HRT_EXPECT_ERROR(r, "s.xml", 2, "longer than 16 bytes");
  auto ok = readStage("<stages>\n<stage name=\"" + name.substr(1) + "\"/>\n</stages>", "s.xml",
                      limits, d);
  EXPECT_TRUE(ok.ok());
}

}  // namespace
}  // namespace hrt::xml
