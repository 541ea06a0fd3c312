// Broken and hostile input: every reader returns an error or a document, never crashes, and
// keeps its allocations bounded.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

using test::describe;

// A reader reduced to "ok or error" plus the location of the error, if any.
using AnyReader = std::function<std::pair<bool, uint32_t>(const std::string&, Diagnostics&)>;

template <class R>
std::pair<bool, uint32_t> outcome(const R& r) {
  return {r.ok(), r.ok() ? 0u : r.error().where.line};
}

struct Sample {
  const char* what;
  AnyReader read;
  std::string text;
};

std::vector<Sample> samples() {
  const LoadLimits limits;
  std::vector<Sample> out;
  out.push_back({"stage",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readStage(t, "f", limits, d));
                 },
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<stages version=\"1\">\n"
                 " <stage name=\"A\" unitWidth=\"1\"><play name=\"p\" skeleton=\"s\" animation=\"a\""
                 " drawingAnimation=\"d\" framerate=\"24\"/><sound name=\"s.wav\" time=\"-3\"/>"
                 "<anchor node=\"n\" play=\"p\"/><meta name=\"m\" value=\"v\"/><skin skinId=\"1\""
                 " name=\"k\"/><group groupId=\"2\" name=\"g\"/><node name=\"n\" skinId=\"0,1\""
                 " groupId=\"2\" drwId=\"3\"/></stage>\n <props name=\"P\"><prop skeleton=\"s\""
                 " animation=\"a\" drawingAnimation=\"d\"/></props>\n</stages>\n"});
  out.push_back({"skeleton",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readSkeletons(t, "f", limits, d));
                 },
                 "<skeletons version=\"1\"><skeleton name=\"Top\"><nodes><peg id=\"0\" name=\"p\"/>"
                 "<read id=\"1\" name=\"r\" visible=\"true\"/><kinematic id=\"2\" name=\"k\"/>"
                 "</nodes><links><link in=\"Top\" out=\"0\" port=\"0\"/><link in=\"0\" out=\"1\"/>"
                 "</links></skeleton></skeletons>"});
  out.push_back({"animation",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readAnimations(t, "f", limits, d));
                 },
                 "<animations><animation name=\"a\"><attrlinks><attrlink node=\"n\" attr=\"skew\""
                 " timedvalue=\"T\"/><attrlink node=\"n\" attr=\"scale.x\" value=\"1.25\"/>"
                 "</attrlinks><timedvalues><bezier name=\"T\"><pt x=\"1\" y=\"-2.5e1\" lx=\"1\""
                 " ly=\"2\" rx=\"3\" ry=\"4\" constSeg=\"true\"/></bezier><catmull name=\"C\""
                 " scaleX=\"60\"><pt x=\"1\" y=\"2\" z=\"3\" lockedInTime=\"1\"/></catmull>"
                 "<pivot name=\"P\"><pt x=\"1\" y=\"2\" z=\"0\" start=\"1\"/></pivot>"
                 "<linear name=\"L\"><pt x=\"1\" y=\"2\"/></linear></timedvalues></animation>"
                 "</animations>"});
  out.push_back({"drawingAnimation",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readDrawingAnimations(t, "f", limits, d));
                 },
                 "<drawingAnimations><drawingAnimation name=\"a\" spritesheet=\"s\"><drawing"
                 " node=\"n\" drwId=\"1\"><drw frame=\"1\" repeat=\"40\" name=\"x.png\""
                 " skinId=\"0\"/><drw name=\"y.png\"/></drawing></drawingAnimation>"
                 "</drawingAnimations>"});
  out.push_back({"spriteSheets",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readSpriteSheets(t, "f", limits, d));
                 },
                 "<!DOCTYPE spritesheets>\n<spritesheets><spritesheet name=\"s\" resolution=\"r\""
                 " filename=\"f.png\" width=\"64\" height=\"32\"><sprite name=\"x.png\""
                 " rect=\"1,2,3,4\" offsetX=\"-1.5\" offsetY=\"2\" scaleX=\"1\" scaleY=\"1\""
                 " angleDegrees=\"0\"/></spritesheet></spritesheets>"});
  out.push_back({"crop",
                 [limits](const std::string& t, Diagnostics& d) {
                   return outcome(readSpriteCrop(t, "f", "n", limits, d));
                 },
                 "<crop centreX=\"14.06\" centreY=\"205.3\" pivotX=\"14.06\" pivotY=\"205.3\""
                 " scaleX=\"1.5\" scaleY=\"1.5\" rectX=\"5\" rectY=\"6\" rectWidth=\"52\""
                 " rectHeight=\"60\"/>\r\n"});
  return out;
}

TEST(XmlRobustness, SampleDocumentsAreValid) {
  for (const Sample& s : samples()) {
    Diagnostics d;
    const auto [ok, line] = s.read(s.text, d);
    EXPECT_TRUE(ok) << s.what << " fails at line " << line;
  }
}

TEST(XmlRobustness, EveryPrefixIsAnErrorOrADocument) {
  for (const Sample& s : samples()) {
    size_t errors = 0;
    for (size_t n = 0; n <= s.text.size(); ++n) {
      Diagnostics d;
      const auto [ok, line] = s.read(s.text.substr(0, n), d);
      if (!ok) {
        ++errors;
        EXPECT_GE(line, 1u) << s.what << " prefix " << n;
      }
    }
    EXPECT_GT(errors, 0u) << s.what;  // at least the empty prefix
  }
}

TEST(XmlRobustness, RandomByteMutationsNeverCrash) {
  std::mt19937 rng(12345);
  const char alphabet[] = "<>/=\"' \n\t&;!?-[]abcdefghijklmnopqrstuvwxyz0123456789.,e+\xff\x80";
  for (const Sample& s : samples()) {
    for (int round = 0; round < 2000; ++round) {
      std::string text = s.text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const size_t at = rng() % text.size();
        const char c = alphabet[rng() % (sizeof(alphabet) - 1)];
        switch (rng() % 3) {
          case 0: text[at] = c; break;
          case 1: text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c); break;
          default: text.erase(at, 1); break;
        }
      }
      Diagnostics d;
      s.read(text, d);  // must simply return
    }
  }
}

TEST(XmlRobustness, BinaryGarbageAndOddEncodings) {
  const std::string inputs[] = {std::string("\0\0\0\0", 4), std::string("\x89PNG\r\n\x1a\n", 8),
                                "\xEF\xBB\xBF<stages/>", "<stages>&bogus;</stages>",
                                "<stages><![CDATA[x]]></stages>", "<!-- only a comment -->",
                                "<stages/><stages/>", "   \n\n  "};
  for (const Sample& s : samples()) {
    for (const std::string& input : inputs) {
      Diagnostics d;
      s.read(input, d);
    }
  }
  Diagnostics d;
  auto bom = readStage("\xEF\xBB\xBF<stages version=\"2\"/>", "f", LoadLimits{}, d);
  ASSERT_TRUE(bom.ok());
  EXPECT_EQ(bom->version, 2);
  auto twoRoots = readStage("<stages/>\n<stages/>", "f", LoadLimits{}, d);
  ASSERT_TRUE(twoRoots.ok());
  ASSERT_EQ(d.size(), 1u) << describe(d);
  EXPECT_NE(d[0].message.find("extra top-level element"), std::string::npos);
  EXPECT_EQ(d[0].where.line, 2u);
  d.clear();
  auto text = readStage("<stages>hello<stage name=\"a\"/></stages>", "f", LoadLimits{}, d);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->clips.size(), 1u);
  ASSERT_EQ(d.size(), 1u) << describe(d);
  EXPECT_NE(d[0].message.find("text inside <stages>"), std::string::npos);
}

TEST(XmlRobustness, DeepNestingDoesNotRecurse) {
  std::string text = "<stages><stage name=\"a\">";
  for (int i = 0; i < 200000; ++i) text += "<x>";
  for (int i = 0; i < 200000; ++i) text += "</x>";
  text += "</stage></stages>";
  Diagnostics d;
  auto r = readStage(text, "f", LoadLimits{}, d);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(d.size(), 1u) << describe(d);  // only the outermost unknown element is visited
}

TEST(XmlRobustness, WarningsAreCapped) {
  std::string text = "<stages>";
  for (int i = 0; i < 10000; ++i) text += "<junk/>";
  text += "</stages>";
  Diagnostics d;
  auto r = readStage(text, "f", LoadLimits{}, d);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(d.size(), 101u);
  EXPECT_NE(d.back().message.find("too many warnings"), std::string::npos);
}

TEST(XmlRobustness, LongNamesAreErrors) {
  LoadLimits limits;
  limits.maxStringLength = 8;
  Diagnostics d;
  auto element = readStage("<stages>\n<abcdefghij/>\n</stages>", "f", limits, d);
  HRT_EXPECT_ERROR(element, "f", 2, "element name longer than 8 bytes");
  auto attribute = readStage("<stages>\n<stage abcdefghij=\"1\"/>\n</stages>", "f", limits, d);
  HRT_EXPECT_ERROR(attribute, "f", 2, "longer than 8 bytes");
  auto crop = readSpriteCrop("<crop centreX=\"1.000000000\"/>", "c", "n", limits, d);
  HRT_EXPECT_ERROR(crop, "c", 1, "longer than 8 bytes");
}

}  // namespace
}  // namespace hrt::xml
