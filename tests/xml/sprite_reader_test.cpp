// spriteSheets.xml and loose-sprite crop files.
#include <gtest/gtest.h>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::countWarnings;
using test::describe;

Result<SpriteSheetFile> readSheets(const std::string& text, Diagnostics& d) {
  return readSpriteSheets(text, "spriteSheets.xml", LoadLimits{}, d);
}

Result<SpriteDoc> readCrop(const std::string& text, Diagnostics& d) {
  return readSpriteCrop(text, "sprites/s/r/a.png.sprite", "a.png", LoadLimits{}, d);
}

TEST(XmlSpriteSheets, ReadsSheetsAndSprites) {
  const std::string text =
      "<!DOCTYPE spritesheets>\n"                                                         // 1
      "<spritesheets>\n"                                                                  // 2
      " <spritesheet resolution=\"ipad\" name=\"sheet\" filename=\"spriteSheets/a.png\">\n"  // 3
      "  <sprite name=\"a.png\" rect=\"327,172,167,133\" scaleX=\"0.7\" scaleY=\"0.8\""
      " offsetX=\"-202.2\" offsetY=\"210.4\" angleDegrees=\"90\"/>\n"                     // 4
      "  <sprite name=\"b.png\" rect=\" 1, 2 ,3,4 \"/>\n"                                 // 5
      " </spritesheet>\n"
      " <spritesheet resolution=\"low\" name=\"sheet\" filename=\"b.png\" width=\"761\""
      " height=\"94\"/>\n"                                                                // 7
      "</spritesheets>\n";
  Diagnostics d;
  auto r = readSheets(text, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->file, "spriteSheets.xml");
  ASSERT_EQ(r->sheets.size(), 2u);
  const SpriteSheetDoc& ipad = r->sheets[0];
  EXPECT_EQ(ipad.name, "sheet");
  EXPECT_EQ(ipad.resolution, "ipad");
  EXPECT_EQ(ipad.filename, "spriteSheets/a.png");
  EXPECT_FALSE(ipad.width.has_value());
  EXPECT_FALSE(ipad.packed);
  EXPECT_EQ(ipad.line, 3u);
  ASSERT_EQ(ipad.sprites.size(), 2u);
  const SpriteDoc& a = ipad.sprites[0];
  EXPECT_EQ(a.name, "a.png");
  EXPECT_TRUE(a.rectValid);
  EXPECT_EQ(a.x, 327);
  EXPECT_EQ(a.y, 172);
  EXPECT_EQ(a.w, 167);
  EXPECT_EQ(a.h, 133);
  EXPECT_EQ(a.scaleX, 0.7);
  EXPECT_EQ(a.scaleY, 0.8);
  EXPECT_EQ(a.offsetX, -202.2);
  EXPECT_EQ(a.offsetY, 210.4);
  EXPECT_EQ(a.angleDegrees, 90);
  EXPECT_EQ(a.line, 4u);
  EXPECT_EQ(a.file, "spriteSheets.xml");
  EXPECT_TRUE(a.sourceImage.empty());
  const SpriteDoc& b = ipad.sprites[1];
  EXPECT_TRUE(b.rectValid);
  EXPECT_EQ(b.x, 1);
  EXPECT_EQ(b.h, 4);
  EXPECT_EQ(b.scaleX, 1);  // defaults
  EXPECT_EQ(b.offsetX, 0);
  EXPECT_EQ(b.angleDegrees, 0);
  EXPECT_EQ(r->sheets[1].width, 761);
  EXPECT_EQ(r->sheets[1].height, 94);
  EXPECT_EQ(r->sheets[1].line, 7u);
}

TEST(XmlSpriteSheets, BadRectDropsTheSpriteWithAWarning) {
  for (const char* rect : {"1,2,3", "1,2,3,4,5", "1,2,3,x", "1.5,2,3,4", "", "1;2;3;4", "1,2,,4",
                           "99999999999,0,1,1"}) {
    Diagnostics d;
    auto r = readSheets(std::string("<spritesheets>\n<spritesheet name=\"s\" resolution=\"r\""
                                    " filename=\"f\">\n<sprite name=\"a\" rect=\"") +
                            rect + "\"/>\n</spritesheet>\n</spritesheets>",
                        d);
    ASSERT_TRUE(r.ok()) << rect << ": " << r.error().toString();
    ASSERT_EQ(r->sheets[0].sprites.size(), 1u);
    EXPECT_FALSE(r->sheets[0].sprites[0].rectValid) << rect;
    ASSERT_EQ(d.size(), 1u) << rect << "\n" << describe(d);
    EXPECT_NE(d[0].message.find("rect"), std::string::npos);
    EXPECT_EQ(d[0].where.line, 3u);
  }
  Diagnostics d;
  auto none = readSheets("<spritesheets><spritesheet name=\"s\" resolution=\"r\" filename=\"f\">"
                         "<sprite name=\"a\"/></spritesheet></spritesheets>",
                         d);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->sheets[0].sprites[0].rectValid);
  EXPECT_EQ(countWarnings(d, "'rect'"), 1) << describe(d);
}

TEST(XmlSpriteSheets, Errors) {
  const std::string head =
      "<spritesheets>\n<spritesheet name=\"s\" resolution=\"r\" filename=\"f\">\n";
  const std::string tail = "\n</spritesheet>\n</spritesheets>";
  Diagnostics d;
  auto negative = readSheets(head + "<sprite name=\"a\" rect=\"0,0,-1,5\"/>" + tail, d);
  HRT_EXPECT_ERROR(negative, "spriteSheets.xml", 3, "negative size");
  auto scale = readSheets(head + "<sprite name=\"a\" rect=\"0,0,1,5\" scaleX=\"inf\"/>" + tail, d);
  HRT_EXPECT_ERROR(scale, "spriteSheets.xml", 3, "attribute 'scaleX' of <sprite> is not a finite");
  auto width = readSheets("<spritesheets>\n<spritesheet width=\"-4\"/>\n</spritesheets>", d);
  HRT_EXPECT_ERROR(width, "spriteSheets.xml", 2, "'width'");
  auto root = readSheets("<!DOCTYPE spritesheets>\n<spritesheet/>", d);
  HRT_EXPECT_ERROR(root, "spriteSheets.xml", 2, "expected <spritesheets>");
}

TEST(XmlSpriteSheets, UnknownThingsWarn) {
  Diagnostics d;
  auto r = readSheets(
      "<spritesheets>\n<spritesheet name=\"s\" resolution=\"r\" filename=\"f\" format=\"png\">\n"
      "<sprite name=\"a\" rect=\"0,0,1,1\" trimmed=\"true\"/>\n<atlas/>\n</spritesheet>\n"
      "</spritesheets>",
      d);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(d.size(), 3u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'format' on <spritesheet> ignored");
  EXPECT_EQ(d[1].message, "unknown attribute 'trimmed' on <sprite> ignored");
  EXPECT_EQ(d[1].where.line, 3u);
  EXPECT_EQ(d[2].message, "unknown element <atlas> ignored");
}

TEST(XmlSpriteCrop, MapsCropToSprite) {
  Diagnostics d;
  auto r = readCrop(
      "<crop centreX=\"14.5\" centreY=\"205.25\" pivotX=\"14.5\" pivotY=\"205.25\" scaleX=\"1.5\""
      " scaleY=\"2\" rectX=\"5\" rectY=\"6\" rectWidth=\"52\" rectHeight=\"60\""
      " angleDegrees=\"30\"/>\r\n",
      d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_EQ(r->name, "a.png");
  EXPECT_EQ(r->file, "sprites/s/r/a.png.sprite");
  EXPECT_EQ(r->line, 1u);
  // The PNG's centre is drawn at −pivot (reference §8.1); the rect's shift from the PNG's centre is
  // added by compile once the PNG's size is known.
  EXPECT_EQ(r->offsetX, -14.5);
  EXPECT_EQ(r->offsetY, -205.25);
  EXPECT_EQ(r->scaleX, 1.5);
  EXPECT_EQ(r->scaleY, 2);
  EXPECT_EQ(r->angleDegrees, 0);   // not read, as by Toon Boom's .tbg importer
  EXPECT_EQ(r->sourceX, 5);
  EXPECT_EQ(r->sourceY, 6);
  EXPECT_EQ(r->w, 52);
  EXPECT_EQ(r->h, 60);
  EXPECT_TRUE(r->rectValid);
  EXPECT_EQ(r->x, 0);  // the place in the packed sheet is compile's choice
  EXPECT_TRUE(r->sourceImage.empty());
}

TEST(XmlSpriteCrop, NoRectMeansWholeImage) {
  Diagnostics d;
  auto r = readCrop("<crop scaleY=\"0.97\" centreX=\"9\" centreY=\"201.1\" angleDegrees=\"0\""
                    " pivotX=\"23.6\" pivotY=\"201.1\" scaleX=\"0.97\"/>",
                    d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_TRUE(d.empty()) << describe(d);
  EXPECT_TRUE(r->rectValid);
  EXPECT_EQ(r->w, 0);
  EXPECT_EQ(r->h, 0);
  EXPECT_EQ(r->sourceX, 0);
  EXPECT_EQ(r->offsetX, -23.6);   // the pivot, not the centre
}

TEST(XmlSpriteCrop, CentreStandsInForAMissingPivot) {
  Diagnostics d;
  auto r = readCrop("<crop centreX=\"7\" centreY=\"-3\"/>", d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_EQ(r->offsetX, -7);
  EXPECT_EQ(r->offsetY, 3);
}

TEST(XmlSpriteCrop, DefaultsAndPartialRect) {
  Diagnostics d;
  auto r = readCrop("<crop/>", d);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->scaleX, 1);
  EXPECT_EQ(r->scaleY, 1);
  EXPECT_EQ(r->offsetX, 0);
  EXPECT_TRUE(d.empty());
  auto partial = readCrop("<crop rectX=\"1\" rectWidth=\"3\"/>", d);
  ASSERT_TRUE(partial.ok());
  EXPECT_FALSE(partial->rectValid);
  EXPECT_EQ(countWarnings(d, "2 of rectX"), 1) << describe(d);
}

TEST(XmlSpriteCrop, Errors) {
  Diagnostics d;
  auto negative = readCrop("\n<crop rectX=\"0\" rectY=\"0\" rectWidth=\"-3\" rectHeight=\"2\"/>", d);
  HRT_EXPECT_ERROR(negative, "sprites/s/r/a.png.sprite", 2, "attribute 'rectWidth' of <crop> is negative");
  auto nan = readCrop("<crop centreX=\"nan\"/>", d);
  HRT_EXPECT_ERROR(nan, "sprites/s/r/a.png.sprite", 1, "'centreX'");
  auto fractional = readCrop("<crop rectX=\"1.5\"/>", d);
  HRT_EXPECT_ERROR(fractional, "sprites/s/r/a.png.sprite", 1, "'rectX'");
  auto root = readCrop("<sprite/>", d);
  HRT_EXPECT_ERROR(root, "sprites/s/r/a.png.sprite", 1, "root element is <sprite>, expected <crop>");
  auto truncated = readCrop("<crop centreX=\"1\"", d);
  HRT_EXPECT_ERROR(truncated, "sprites/s/r/a.png.sprite", 1, "malformed XML");
}

TEST(XmlSpriteCrop, UnknownThingsWarn) {
  Diagnostics d;
  auto r = readCrop("<crop centreX=\"1\" blur=\"2\"><mask/></crop>", d);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(d.size(), 2u) << describe(d);
  EXPECT_EQ(d[0].message, "unknown attribute 'blur' on <crop> ignored");
  EXPECT_EQ(d[1].message, "unknown element <mask> ignored");
}

}  // namespace
}  // namespace hrt::xml
