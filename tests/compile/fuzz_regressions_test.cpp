// Every input the fuzzers found that once crashed or broke an invariant (fuzz/regressions/) is
// replayed here through the public loaders, so the normal and sanitizer builds keep them fixed.
#include <gtest/gtest.h>

#include <filesystem>

#include "fuzz_support.hpp"
#include "hrt/convert.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"
#include "io/png.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
const fs::path kRegressions = fs::path(HRT_SOURCE_DIR) / "fuzz" / "regressions";

// Whatever loads must evaluate, convert, and open again from the compiled file.
void exercise(const Project& p, const testing::TempDir& dir) {
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    for (double f : {0.0, 1.0, 2.5, static_cast<double>(p.clips[c].length)}) pose.evaluate(f);
  }
  const std::string out = dir / "again.hrt";
  Status written = writeCompiledProject(p, out, {});
  ASSERT_TRUE(written) << written.error().toString();
  Result<LoadedProject> reopened = loadProject(out);
  ASSERT_TRUE(reopened) << reopened.error().toString();
}

// Writes a fuzz_project_xml input (fuzz_support.hpp: five files in one container) as a folder.
void writeContainer(const std::string& input, const fs::path& dir) {
  fuzz::MemorySource source{LoadLimits{}};
  fuzz::splitContainer(input, source);
  for (const auto& [path, bytes] : source.files()) testing::writeFile(dir / path, bytes);
}

TEST(FuzzRegressions, ProjectXmlInputsLoadOrFailCleanly) {
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(kRegressions / "project_xml")) {
    testing::TempDir dir;
    writeContainer(testing::readFile(e.path()), dir.path());
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(dir.str());
    if (loaded) exercise(*loaded->project, dir);
    ++replayed;
  }
  EXPECT_GT(replayed, 0);
}

TEST(FuzzRegressions, CompiledFilesLoadOrFailCleanly) {
  for (const auto& e : fs::directory_iterator(kRegressions / "hrt_file")) {
    testing::TempDir dir;
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(e.path().string());
    if (loaded) {
      exercise(*loaded->project, dir);
    } else {
      EXPECT_GE(loaded.error().where.offset, 0) << loaded.error().toString();
    }
  }
}

TEST(FuzzRegressions, PngInputsDecodeOrFailCleanly) {
  for (const auto& e : fs::directory_iterator(kRegressions / "png")) {
    SCOPED_TRACE(e.path().filename().string());
    Result<io::Image> image = io::decodePng(testing::readFile(e.path()), e.path().filename().string(), {});
    if (image) {
      EXPECT_EQ(image->rgba.size(), static_cast<size_t>(image->width) * image->height * 4);
    }
  }
}

}  // namespace
}  // namespace hrt
