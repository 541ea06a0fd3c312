#include "xml/left_out_elements.hpp"

#include <gtest/gtest.h>

#include "xml/readers.hpp"

namespace hrt::xml {
namespace {

using detail::withoutLeftOutElements;

const NameSet kKeepB = {"b"};

std::string cut(std::string_view text, const NameSet& keep = kKeepB) {
  std::optional<std::string> out = withoutLeftOutElements(text, "animation", keep);
  EXPECT_TRUE(out.has_value()) << text;
  return out.value_or("<failed>");
}

TEST(XmlLeftOutElements, CutsTheRootsChildrenNotKeptDownToTheirLineBreaks) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<animations>\n"
      " <animation name=\"a\">\n  <timedvalues><bezier name=\"T\"><pt x=\"1\"/></bezier></timedvalues>\n </animation>\n"
      " <animation name='b'><attrlinks/></animation>\n"
      " <animation name=\"c\"/>\n"
      "</animations>\n";
  EXPECT_EQ(cut(text),
            "<?xml version=\"1.0\"?>\n<animations>\n \n\n\n <animation name='b'><attrlinks/></animation>\n \n"
            "</animations>\n");
  // Every kept element stays on its line: the reader's line numbers are the file's.
  Diagnostics whole, some;
  Result<AnimationFile> all = readAnimations(text, "animation.xml", {}, whole);
  Result<AnimationFile> kept = readAnimations(text, "animation.xml", {}, some, &kKeepB);
  ASSERT_TRUE(all && kept);
  ASSERT_EQ(kept->animations.size(), 1u);
  EXPECT_EQ(kept->animations[0].name, "b");
  EXPECT_EQ(kept->animations[0].line, all->animations[1].line);
  EXPECT_EQ(kept->animations[0].line, 6u);
}

TEST(XmlLeftOutElements, FollowsWhatCouldHideOrNestAnEndTag) {
  // A comment, CDATA, a processing instruction or an element of the same name inside a cut
  // element: the quick search for its end tag gives way to the tag-by-tag scan.
  for (const std::string& inner : std::vector<std::string>{
           "<!-- </animation> -->", "<![CDATA[</animation>]]>", "<?pi </animation>?>",
        "<animation name=\"b\"><x/></animation>", "<pt v=\"a > b\" w='>'/>"}) {
    const std::string text = "<animations>\n<animation name=\"a\">" + inner + "\n</animation><animation name=\"b\"/></animations>";
    EXPECT_EQ(cut(text), "<animations>\n\n<animation name=\"b\"/></animations>") << inner;
  }
  // A '<' in an attribute value is not XML (pugixml reads it all the same): a left-out element
  // may end at an end tag written inside one, and what follows is then read as markup.
  const std::string lenient = "<animations><animation name=\"a\"><pt v='</animation>'/></animation></animations>";
  EXPECT_FALSE(withoutLeftOutElements(lenient, "animation", kKeepB));   // unbalanced after the early end
  // Deeper elements of the tag's name are not the root's children: only those are cut.
  EXPECT_EQ(cut("<animations><animation name=\"b\"><animation name=\"a\"/></animation></animations>"),
            "<animations><animation name=\"b\"><animation name=\"a\"/></animation></animations>");
  // Other children of the root, and names pugixml decodes (an entity reference; a tab or line
  // break, which it reads as a space), are left to the reader. Found by fuzz_animation_xml.
  for (const std::string& name : {std::string("&#97;"), std::string("b\tc"), std::string("b\nc"), std::string("b\rc")}) {
    const std::string text = "<animations><other name=\"a\"/><animation name=\"" + name + "\"/></animations>";
    EXPECT_EQ(cut(text), text) << name;
  }
  Diagnostics d;
  const NameSet spaced = {"b c"};
  Result<AnimationFile> tab = readAnimations("<animations><animation name=\"b\tc\"/></animations>", "a", {}, d, &spaced);
  ASSERT_TRUE(tab);
  ASSERT_EQ(tab->animations.size(), 1u);
  EXPECT_EQ(tab->animations[0].name, "b c");
  // Without a name attribute the element stays too (the reader warns about it).
  EXPECT_EQ(cut("<animations><animation/></animations>"), "<animations><animation/></animations>");
  EXPECT_EQ(cut("<!DOCTYPE animations>\n<animations>\n<animation name=\"a\"></animation></animations>"),
            "<!DOCTYPE animations>\n<animations>\n</animations>");
}

TEST(XmlLeftOutElements, GivesUpOnWhatItDoesNotFollow) {
  for (const std::string& text : std::vector<std::string>{
           "<!DOCTYPE a [<!ENTITY x \"y\">]><animations/>", "<animations><!-- open", "<animations><animation name=\"a\">",
        "<animations></animations></animations>", "<animations><animation name=\"a></animations>",
        "<animations><animation name=\"a\" x></animation></animations>", "< animations/>", "<animations><![CDATA[",
        std::string("<\0a\0n\0i\0/\0>\0", 12)}) {
    EXPECT_FALSE(withoutLeftOutElements(text, "animation", kKeepB)) << text;
  }
  // The reader then parses the text whole, and reports what is wrong with it.
  Diagnostics d;
  Result<AnimationFile> r = readAnimations("<animations><animation name=\"a\">", "animation.xml", {}, d, &kKeepB);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("malformed XML"), std::string::npos) << r.error().toString();
}

TEST(XmlLeftOutElements, EmptyAndHugeInputs) {
  EXPECT_EQ(cut(""), "");
  EXPECT_EQ(cut("no markup"), "no markup");
  const NameSet none;
  std::string many = "<animations>";
  for (int i = 0; i < 100000; ++i) many += "<animation name=\"n" + std::to_string(i) + "\"><pt x=\"1\"/></animation>\n";
  many += "</animations>";
  EXPECT_EQ(cut(many, none), "<animations>" + std::string(100000, '\n') + "</animations>");
}

}  // namespace
}  // namespace hrt::xml
