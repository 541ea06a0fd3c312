// Error catalogue, XML exports (docs/errors.md): each case damages a copy of examples/demo and
// checks that the message names the file, the line and the problem. Problems the reference
// runtime tolerates are warnings (the load goes on), with the same file:line precision.
#include <gtest/gtest.h>

#include "errors/damaged_export.hpp"

namespace hrt::testing {
namespace {

TEST(ErrorCatalogue, MissingExportFileIsNamed) {
  for (const char* file : {"stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml"}) {
    DamagedExport e;
    e.remove(file);
    Result<LoadedProject> loaded = e.load();
    ASSERT_FALSE(loaded) << file;
    EXPECT_EQ(loaded.error().where.file, file);
    EXPECT_TRUE(contains(loaded.error().toString(), std::string(file) + ": file not found in " + e.root()))
        << loaded.error().toString();
  }
}

TEST(ErrorCatalogue, MissingExportFolderIsNamed) {
  DamagedExport e;
  const std::string missing = e.root() + "-nowhere";
  Result<LoadedProject> loaded = loadProject(missing);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().toString(), missing + ": no such folder or file");
}

TEST(ErrorCatalogue, WrongRootElementIsNamedWithItsLine) {
  struct Case {
    const char* file;
    const char* root;
  };
  for (const Case c : {Case{"stage.xml", "stages"}, Case{"skeleton.xml", "skeletons"},
                       Case{"animation.xml", "animations"}, Case{"drawingAnimation.xml", "drawingAnimations"},
                       Case{"spriteSheets.xml", "spritesheets"}}) {
    SCOPED_TRACE(c.file);
    DamagedExport e;
    const std::string open = std::string("<") + c.root + ">", close = std::string("</") + c.root + ">";
    const uint32_t line = e.replace(c.file, open, "<export>");
    e.replace(c.file, close, "</export>");
    Result<LoadedProject> loaded = e.load();
    ASSERT_FALSE(loaded);
    expectAt(loaded.error(), c.file, line, "root element is <export>, expected <" + std::string(c.root) + ">");
  }
}

TEST(ErrorCatalogue, MalformedXmlNamesTheLine) {
  DamagedExport e;
  const uint32_t line = e.replace("skeleton.xml", R"(<peg id="6" name="Hop_Head-P"/>)", R"(<peg id="6" name="Hop_Head-P">)");
  Result<LoadedProject> loaded = e.load();
  ASSERT_FALSE(loaded);
  // pugixml reports the mismatch where the enclosing element closes, after the damaged line.
  EXPECT_EQ(loaded.error().where.file, "skeleton.xml");
  EXPECT_GT(loaded.error().where.line, line) << loaded.error().toString();
  EXPECT_TRUE(contains(loaded.error().toString(), "malformed XML")) << loaded.error().toString();
}

TEST(ErrorCatalogue, DanglingSkeletonAnimationAndDrawingAnimationNames) {
  struct Case {
    const char* attribute;
    const char* what;
    const char* file;
  };
  for (const Case c : {Case{"skeleton", "skeleton", "skeleton.xml"}, Case{"animation", "animation", "animation.xml"},
                       Case{"drawingAnimation", "drawing animation", "drawingAnimation.xml"}}) {
    SCOPED_TRACE(c.attribute);
    DamagedExport e;
    const std::string value = std::string(c.attribute) == "skeleton" ? "Hop" : "Walk_Hop";
    const std::string from = std::string(" ") + c.attribute + "=\"" + value + "\"";
    const uint32_t line = e.replace("stage.xml", from, std::string(" ") + c.attribute + "=\"Nobody\"");
    Result<LoadedProject> loaded = e.load();
    ASSERT_FALSE(loaded);
    expectAt(loaded.error(), "stage.xml", line,
             std::string("names ") + c.what + " 'Nobody', which " + c.file + " does not define");
  }
}

TEST(ErrorCatalogue, DanglingSheetNameIsAWarningWithItsLine) {
  DamagedExport e;
  const uint32_t line = e.replace("drawingAnimation.xml", R"(spritesheet="demo" name="Wave_Hop")",
                                  R"(spritesheet="nosuchsheet" name="Wave_Hop")");
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();   // the reference draws nothing for it
  const Diagnostic* w = findWarning(loaded->diagnostics, "sprite sheet 'nosuchsheet', which no sheet provides");
  ASSERT_NE(w, nullptr);
  expectAt(*w, "drawingAnimation.xml", line, "drawing animation 'Wave_Hop' uses sprite sheet 'nosuchsheet'");
}

TEST(ErrorCatalogue, DanglingSpriteNameIsAWarningWithItsLine) {
  DamagedExport e;
  const uint32_t line = e.replace("drawingAnimation.xml", R"(name="1-Hop_Hand_L-1.png")", R"(name="no-such-sprite.png")");
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Diagnostic* w = findWarning(loaded->diagnostics, "'no-such-sprite.png'");
  ASSERT_NE(w, nullptr);
  expectAt(*w, "drawingAnimation.xml", line, "sprite 'no-such-sprite.png' is in no resolution of sheet 'demo'");
}

TEST(ErrorCatalogue, LinkToAnUnknownIdIsAWarningWithItsLine) {
  for (const char* link : {R"(<link in="2" out="99"/>)", R"(<link in="77" out="3"/>)"}) {
    SCOPED_TRACE(link);
    DamagedExport e;
    const uint32_t line = e.replace("skeleton.xml", R"(<link in="2" out="3"/>)", link);
    Result<LoadedProject> loaded = e.load();
    ASSERT_TRUE(loaded) << loaded.error().toString();   // older exports link undeclared pegs
    const Diagnostic* w = findWarning(loaded->diagnostics, "link names undeclared node");
    ASSERT_NE(w, nullptr);
    expectAt(*w, "skeleton.xml", line, std::string("undeclared node '") + (link[10] == '2' ? "99" : "77") + "'");
  }
}

TEST(ErrorCatalogue, CyclicLinkNamesTheLinkClosingTheCycle) {
  DamagedExport e;
  // 6 (Hop_Head-P) hangs below 1 (Hop_Body-P): making 1 a child of 6 closes a cycle.
  const uint32_t line = e.replace("skeleton.xml", R"(<link in="0" out="1"/>)", R"(<link in="6" out="1"/>)");
  Result<LoadedProject> loaded = e.load();
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "skeleton.xml");
  EXPECT_GE(loaded.error().where.line, line) << loaded.error().toString();
  EXPECT_TRUE(contains(loaded.error().toString(), "cyclic link")) << loaded.error().toString();
  EXPECT_TRUE(contains(loaded.error().toString(), "in skeleton 'Hop'")) << loaded.error().toString();
}

TEST(ErrorCatalogue, DuplicateNodeIdIsAWarningAtTheSecondDeclaration) {
  DamagedExport e;
  const uint32_t line = e.replace("skeleton.xml", R"(<peg id="2" name="Hop_Arm_L-P"/>)", R"(<peg id="1" name="Hop_Arm_L-P"/>)");
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Diagnostic* w = findWarning(loaded->diagnostics, "duplicate node id '1'");
  ASSERT_NE(w, nullptr);
  expectAt(*w, "skeleton.xml", line, "this declaration is ignored");
}

TEST(ErrorCatalogue, DuplicateClipAndSkeletonNames) {
  DamagedExport e;
  const uint32_t line = e.replace("stage.xml", R"(<stage name="Hop_Walk">)", R"(<stage name="Hop_Idle">)");
  Result<LoadedProject> loaded = e.load();
  if (loaded) {
    const Diagnostic* w = findWarning(loaded->diagnostics, "Hop_Idle");
    ASSERT_NE(w, nullptr);
    expectAt(*w, "stage.xml", line, "'Hop_Idle'");
  } else {
    expectAt(loaded.error(), "stage.xml", line, "'Hop_Idle'");
  }
}

TEST(ErrorCatalogue, NonNumericNanAndInfiniteAttributes) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* problem;
  };
  for (const Case c : {
           Case{"animation.xml", R"(<pt x="1" y="0" rx="9")", R"(<pt x="one" y="0" rx="9")",
                "attribute 'x' of <pt> is not a finite number: 'one'"},
           Case{"animation.xml", R"(<pt x="1" y="0" rx="9")", R"(<pt x="1" y="nan" rx="9")",
                "attribute 'y' of <pt> is not a finite number: 'nan'"},
           Case{"animation.xml", R"(<pt x="1" y="0" rx="9")", R"(<pt x="1" y="0" rx="-inf")",
                "attribute 'rx' of <pt> is not a finite number: '-inf'"},
           Case{"animation.xml", R"(<pt x="1" y="0" rx="9")", R"(<pt x="1" y="1e999" rx="9")",
                "attribute 'y' of <pt> is not a finite number: '1e999'"},
           Case{"drawingAnimation.xml", R"(frame="1" repeat="24")", R"(frame="NaN" repeat="24")",
                "attribute 'frame' of <drw> is not a finite number: 'NaN'"},
           Case{"drawingAnimation.xml", R"(frame="1" repeat="24")", R"(frame="1" repeat="24x")",
                "attribute 'repeat' of <drw> is not a finite number: '24x'"},
           Case{"spriteSheets.xml", R"(width="1024")", R"(width="wide")", "'width'"},
           Case{"spriteSheets.xml", R"(offsetX="96")", R"(offsetX="inf")", "'offsetX'"},
       }) {
    SCOPED_TRACE(std::string(c.file) + ": " + c.to);
    DamagedExport e;
    const uint32_t line = e.replace(c.file, c.from, c.to);
    Result<LoadedProject> loaded = e.load();
    ASSERT_FALSE(loaded);
    expectAt(loaded.error(), c.file, line, c.problem);
  }
}

TEST(ErrorCatalogue, MalformedRectIsAWarningWithItsLine) {
  DamagedExport e;
  const uint32_t line = e.replace("spriteSheets.xml", R"(rect="240,184,64,52")", R"(rect="240,1x84,64,52")");
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Diagnostic* w = findWarning(loaded->diagnostics, "not four comma-separated integers");
  ASSERT_NE(w, nullptr);
  expectAt(*w, "spriteSheets.xml", line, "rect '240,1x84,64,52'");
  // Named with the export it is in.
  EXPECT_EQ(w->where.container, e.root());
  EXPECT_EQ(w->toString().rfind(e.root() + "/spriteSheets.xml:" + std::to_string(line) + ": warning: ", 0), 0u)
      << w->toString();
}

// A missing file is one error, not also every name the other files take from it.
TEST(ErrorCatalogue, AMissingSkeletonIsOneErrorInValidation) {
  DamagedExport e;
  e.remove("skeleton.xml");
  std::vector<std::string> errors;
  for (const Diagnostic& d : validateExport(e.root())) {
    if (d.severity == Severity::Error) errors.push_back(d.toString());
  }
  ASSERT_EQ(errors.size(), 1u) << ::testing::PrintToString(errors);
  EXPECT_NE(errors[0].find("skeleton.xml: error: file not found"), std::string::npos) << errors[0];
}

// A number too large for the rect is called that, not "not four integers".
TEST(ErrorCatalogue, AnOverflowingRectSaysItOverflows) {
  DamagedExport e;
  const uint32_t line = e.replace("spriteSheets.xml", R"(rect="240,184,64,52")", R"(rect="240,184,99999999999,52")");
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  for (const Diagnostic& d : loaded->diagnostics) {
    EXPECT_EQ(d.message.find("not four comma-separated integers"), std::string::npos) << d.toString();
  }
  const Diagnostic* w = findWarning(loaded->diagnostics, "overflows a 32-bit integer");
  ASSERT_NE(w, nullptr);
  expectAt(*w, "spriteSheets.xml", line, "rect '240,184,99999999999,52', whose value '99999999999' overflows");
}

// A file of a folder or archive is named with the export it is in, so that a game loading many
// can tell whose stage.xml:3 it is (warnings: MalformedRectIsAWarningWithItsLine).
TEST(ErrorCatalogue, ErrorsNameTheExportTheirFileIsIn) {
  DamagedExport e;
  e.replace("stage.xml", R"(<stage name="Hop_Idle">)", R"(<stage name="Hop_Idle" bogus=">)");
  Result<LoadedProject> broken = e.load();
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().where.container, e.root());
  EXPECT_EQ(broken.error().toString().rfind(e.root() + "/stage.xml:", 0), 0u) << broken.error().toString();
}

}  // namespace
}  // namespace hrt::testing
