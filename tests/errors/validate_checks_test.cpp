// What `hrt validate` (hrt::validateExport) reports beyond what loading reports: problems the
// loader tolerates, as the reference runtime does, but that break a character
// (src/compile/export_checks.hpp). Each case damages a copy of examples/demo.
#include <gtest/gtest.h>

#include "errors/damaged_export.hpp"

namespace hrt::testing {
namespace {

// The one diagnostic of `severity` whose message contains `problem`.
const Diagnostic* find(const Diagnostics& diagnostics, Severity severity, const std::string& problem) {
  const Diagnostic* found = nullptr;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == severity && contains(d.message, problem)) {
      EXPECT_EQ(found, nullptr) << "two diagnostics say '" << problem << "'";
      found = &d;
    }
  }
  if (!found) {
    std::string all;
    for (const Diagnostic& d : diagnostics) all += "\n  " + d.toString();
    ADD_FAILURE() << "no " << (severity == Severity::Error ? "error" : "warning") << " says '" << problem
                  << "'; diagnostics:" << all;
  }
  return found;
}

size_t errorsIn(const Diagnostics& diagnostics) {
  size_t n = 0;
  for (const Diagnostic& d : diagnostics) n += d.severity == Severity::Error;
  return n;
}

TEST(ValidateChecks, TheDemoHasNoErrorsAndNoneOfTheseWarnings) {
  DamagedExport e;
  const Diagnostics diagnostics = validateExport(e.root());
  EXPECT_EQ(errorsIn(diagnostics), 0u);
  for (const Diagnostic& d : diagnostics) {
    EXPECT_FALSE(contains(d.message, "no <timedvalues>") || contains(d.message, "shows no drawing")) << d.toString();
  }
}

TEST(ValidateChecks, LinksToMissingTimedValuesAreSummarisedPerFile) {
  DamagedExport e;
  const uint32_t first = e.replace("animation.xml", R"(timedvalue="ATV-0D0E0000005A1D01")", R"(timedvalue="Gone1")");
  for (const char* id : {"02", "03", "04", "05"}) {
    e.replace("animation.xml", std::string(R"(timedvalue="ATV-0D0E0000005A1D)") + id + "\"",
              std::string(R"(timedvalue="Gone)") + id + "\"");
  }
  const Diagnostics diagnostics = validateExport(e.root());
  const Diagnostic* d = find(diagnostics, Severity::Warning, "5 attrlinks name timedvalues that no <timedvalues>");
  ASSERT_NE(d, nullptr);
  expectAt(*d, "animation.xml", first, "'Gone1', 'Gone02', 'Gone03', …");
  EXPECT_TRUE(loadProject(e.root())) << "loading still tolerates them, as the reference does";
}

// Damaged curve points: frames out of order, an absurd value, a frame of a trillion (that one is a
// load error already; validation reports it too).
TEST(ValidateChecks, DamagedCurvePointsAreErrors) {
  struct Case {
    const char* to;
    const char* problem;
  };
  for (const Case c : {Case{R"(<pt x="1" y="0" rx="25" ry="0")",
                            "point at frame 1 does not come after the previous point's frame 1"},
                       Case{R"(<pt x="25" y="1e300" rx="25" ry="0")", "value 1e+300 is beyond ±1e+06"},
                       Case{R"(<pt x="1e12" y="0" rx="25" ry="0")", "'x' of <pt> is '1e12', beyond the frame limit"}}) {
    SCOPED_TRACE(c.to);
    DamagedExport e;
    const uint32_t line = e.replace("animation.xml", R"(<pt x="25" y="0" rx="25" ry="0")", c.to);
    const Diagnostics diagnostics = validateExport(e.root());
    const Diagnostic* d = find(diagnostics, Severity::Error, c.problem);
    ASSERT_NE(d, nullptr);
    expectAt(*d, "animation.xml", line, c.problem);
  }
}

TEST(ValidateChecks, ARectThatIsNotFourIntegersIsAnError) {
  DamagedExport e;
  const uint32_t line = e.replace("spriteSheets.xml", R"(rect="240,184,64,52")", R"(rect="240,184,64")");
  const Diagnostics diagnostics = validateExport(e.root());
  const Diagnostic* d = find(diagnostics, Severity::Error, "not four comma-separated integers");
  ASSERT_NE(d, nullptr);
  expectAt(*d, "spriteSheets.xml", line, "sprite '1-Hop_Hand_L-1.png'");
  // Loading keeps the reference's behaviour: the sprite is dropped with a warning.
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  EXPECT_NE(findWarning(loaded->diagnostics, "not four comma-separated integers"), nullptr);
}

TEST(ValidateChecks, AClipThatShowsNoDrawingIsAWarning) {
  DamagedExport e;
  e.replace("drawingAnimation.xml", R"(<drw frame="1" repeat="24" name="20-Balloon-1.png"/>)", "");
  const Diagnostics diagnostics = validateExport(e.root());
  const Diagnostic* d = find(diagnostics, Severity::Warning, "shows no drawing at any frame");
  ASSERT_NE(d, nullptr);
  expectAt(*d, "stage.xml", 21, "props clip 'Hop_Props'");
}

TEST(ValidateChecks, TheLooseSpriteDemoValidates) {
  const std::string loose = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";
  const Diagnostics diagnostics = validateExport(loose);
  std::string all;
  for (const Diagnostic& d : diagnostics) all += "\n  " + d.toString();
  EXPECT_TRUE(diagnostics.empty()) << all;
}

}  // namespace
}  // namespace hrt::testing
