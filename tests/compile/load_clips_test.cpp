// LoadOptions::clips: a load that names its clips reads only what they play, and poses them as
// the whole export does.
#include <gtest/gtest.h>

#include <filesystem>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"
#include "report/pose_report.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
const std::string kDemoLoose = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";

Result<LoadedProject> loadClips(const std::string& path, std::vector<std::string> clips) {
  LoadOptions options;
  options.clips = std::move(clips);
  return loadProject(path, options);
}

std::string poseOf(const Project& p, Index clip) {
  report::PoseReportOptions options;
  options.exportName = "x";
  Result<std::string> json = report::poseReport(p, clip, options);
  EXPECT_TRUE(json) << json.error().toString();
  return json ? *json : std::string();
}

// Each clip of the export loaded alone: the project holds it only, with fewer or as many
// animations, curves and sheets, and it poses as in the whole project, bit for bit.
void expectEachClipAloneAsInTheWhole(const std::string& path) {
  Result<LoadedProject> whole = loadProject(path);
  ASSERT_TRUE(whole) << whole.error().toString();
  const Project& all = *whole->project;
  for (Index c = 0; c < all.clips.size(); ++c) {
    const std::string name(all.str(all.clips[c].name));
    SCOPED_TRACE(path + " clip " + name);
    Result<LoadedProject> alone = loadClips(path, {name});
    ASSERT_TRUE(alone) << alone.error().toString();
    const Project& one = *alone->project;
    size_t sameName = 0;
    for (const Clip& clip : all.clips) sameName += all.str(clip.name) == name ? 1 : 0;
    ASSERT_EQ(one.clips.size(), sameName);
    EXPECT_LE(one.animations.size(), all.animations.size());
    EXPECT_LE(one.curves.size(), all.curves.size());
    EXPECT_LE(one.skeletons.size(), all.skeletons.size());
    EXPECT_LE(one.sheets.size(), all.sheets.size());
    EXPECT_EQ(poseOf(one, one.findClip(name)), poseOf(all, c));
  }
}

TEST(LoadClips, EachDemoClipAloneAsInTheWholeExport) {
  expectEachClipAloneAsInTheWhole(kDemo);
  expectEachClipAloneAsInTheWhole(kDemoLoose);   // loose sprites/ folders, in a .tbg
}

TEST(LoadClips, EachSampleClipAloneAsInTheWholeExport) {
  const fs::path samples = testing::samplesDir();
  if (!fs::exists(samples)) GTEST_SKIP() << samples << " not found: sample clips skipped";
  size_t exports = 0;
  for (const auto& e : fs::directory_iterator(samples)) {
    if (!e.is_directory()) continue;
    expectEachClipAloneAsInTheWhole(e.path().string());
    ++exports;
  }
  EXPECT_GE(exports, 10u);
}

TEST(LoadClips, ReadsOnlyWhatTheClipsPlay) {
  Result<LoadedProject> whole = loadProject(kDemo);
  Result<LoadedProject> walk = loadClips(kDemo, {"Hop_Walk"});
  Result<LoadedProject> two = loadClips(kDemo, {"Hop_Props", "Hop_Walk", "Hop_Walk"});
  ASSERT_TRUE(whole && walk && two);
  EXPECT_EQ(whole->project->animations.size(), 4u);
  EXPECT_EQ(walk->project->animations.size(), 1u);
  EXPECT_EQ(walk->project->skeletons.size(), 1u);
  EXPECT_EQ(walk->project->drawingAnimations.size(), 1u);
  EXPECT_LT(walk->project->curves.size(), whole->project->curves.size());
  // A name given twice is one clip; the project keeps the file's order.
  ASSERT_EQ(two->project->clips.size(), 2u);
  EXPECT_EQ(two->project->str(two->project->clips[0].name), "Hop_Walk");
  EXPECT_EQ(two->project->str(two->project->clips[1].name), "Hop_Props");
  EXPECT_EQ(two->project->skeletons.size(), 2u);
}

TEST(LoadClips, AnUnknownNameIsAnErrorListingTheClips) {
  Result<LoadedProject> r = loadClips(kDemo, {"Hop_Walk", "Hop_Run"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NotFound);
  EXPECT_EQ(r.error().toString(), kDemo + "/stage.xml: no clip named 'Hop_Run'; its clips are 'Hop_Idle', "
                                          "'Hop_Walk', 'Hop_Wave', 'Hop_Props'");
}

TEST(LoadClips, HostileNames) {
  // Empty, huge, a format string, control characters: each is a name no clip has.
  const std::string huge(1 << 20, 'x');
  for (const std::string& name : {std::string(), huge, std::string("%s%n%x"), std::string("\n\t\x01", 3)}) {
    Result<LoadedProject> r = loadClips(kDemo, {name});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::NotFound);
    EXPECT_LT(r.error().message.size(), 400u) << "the name is quoted cut short";
  }
  // Many names: every one is checked, and the first unknown one is named.
  std::vector<std::string> many(100000, "Hop_Idle");
  many.push_back("nope");
  Result<LoadedProject> r = loadClips(kDemo, many);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("'nope'"), std::string::npos);
}

TEST(LoadClips, ACompiledFileOpensWholeAndConvertKeepsTheSelection) {
  testing::TempDir dir;
  Result<LoadedProject> idle = loadClips(kDemo, {"Hop_Idle"});
  ASSERT_TRUE(idle);
  const std::string out = dir / "idle.hrt";
  ASSERT_TRUE(writeCompiledProject(*idle->project, out, {}));
  Result<LoadedProject> compiled = loadClips(out, {"Hop_Walk"});   // the option is for exports
  ASSERT_TRUE(compiled) << compiled.error().toString();
  ASSERT_EQ(compiled->project->clips.size(), 1u);
  EXPECT_EQ(compiled->project->str(compiled->project->clips[0].name), "Hop_Idle");
}

TEST(LoadClips, ValidationChecksEveryClip) {
  LoadOptions options;
  options.clips = {"Hop_Run"};
  const Diagnostics d = validateExport(kDemo, options);
  for (const Diagnostic& diagnostic : d) EXPECT_NE(diagnostic.severity, Severity::Error) << diagnostic.message;
}

}  // namespace
}  // namespace hrt
