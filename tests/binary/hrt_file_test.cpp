// Compiled .hrt files: identical evaluation to the XML they came from, versioning, verification of
// damaged files, atomic writes, embedded textures.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "binary/format.hpp"
#include "binary/project_file.hpp"
#include "binary/project_image.hpp"
#include "hrt/convert.hpp"
#include "hrt/textures.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"
#include "report/pose_report.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
const std::string kLooseDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";

std::shared_ptr<const Project> load(const std::string& path) {
  Result<LoadedProject> loaded = loadProject(path);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  return loaded ? loaded->project : nullptr;
}

std::string convert(const std::string& exportPath, const std::string& out, bool embed = false) {
  auto project = load(exportPath);
  ConvertOptions options;
  options.embedTextures = embed;
  Status s = writeCompiledProject(*project, out, options);
  EXPECT_TRUE(s) << s.error().toString();
  return testing::readFile(out);
}

std::string poseOf(const Project& p, Index clip) {
  report::PoseReportOptions options;
  options.exportName = "x";
  Result<std::string> json = report::poseReport(p, clip, options);
  EXPECT_TRUE(json);
  return json ? *json : std::string();
}

void expectSamePoses(const std::string& exportPath) {
  TempDir dir;
  const std::string out = dir / "project.hrt";
  convert(exportPath, out);
  auto xml = load(exportPath);
  auto compiled = load(out);
  ASSERT_TRUE(xml && compiled);
  ASSERT_EQ(xml->clips.size(), compiled->clips.size());
  for (Index c = 0; c < xml->clips.size(); ++c) {
    EXPECT_EQ(poseOf(*xml, c), poseOf(*compiled, c)) << exportPath << " clip " << xml->str(xml->clips[c].name);
  }
}

TEST(BinaryFile, DemoPosesAreIdenticalFromHrtAndFromXml) { expectSamePoses(kDemo); }

TEST(BinaryFile, SamplePosesAreIdenticalFromHrtAndFromXml) {
  const fs::path samples = testing::samplesDir();
  if (!fs::exists(samples)) GTEST_SKIP() << samples << " not found: sample equivalence skipped";
  for (const auto& e : fs::directory_iterator(samples)) {
    if (e.is_directory()) expectSamePoses(e.path().string());
  }
}

TEST(BinaryFile, CompiledFileIsAFractionOfTheXml) {
  const fs::path wishling = fs::path(testing::samplesDir()) / "wishling";
  if (!fs::exists(wishling)) GTEST_SKIP() << wishling << " not found";
  TempDir dir;
  const size_t hrtSize = convert(wishling.string(), dir / "w.hrt").size();
  size_t xmlSize = 0;
  for (const auto& e : fs::directory_iterator(wishling)) {
    if (e.path().extension() == ".xml") xmlSize += fs::file_size(e.path());
  }
  std::printf("[binary] wishling: %zu bytes of XML, %zu bytes compiled (%.1f%%)\n", xmlSize, hrtSize,
              100.0 * static_cast<double>(hrtSize) / static_cast<double>(xmlSize));
  EXPECT_LE(hrtSize * 4, xmlSize);
}

// Issue 16's size target: every export of 100 KB of XML or more compiles to at most a quarter of
// it, the project's demo included (its 415 timed values are 102 distinct curves).
TEST(BinaryFile, EveryExportOf100KBCompilesToAQuarterOfItsXml) {
  std::vector<fs::path> exports{kDemo};
  const fs::path samples = testing::samplesDir();
  if (fs::exists(samples)) {
    for (const auto& e : fs::directory_iterator(samples)) {
      if (e.is_directory()) exports.push_back(e.path());
    }
  }
  TempDir dir;
  for (const fs::path& path : exports) {
    size_t xmlSize = 0;
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.path().extension() == ".xml") xmlSize += fs::file_size(e.path());
    }
    if (xmlSize < 100 * 1000) continue;
    const size_t hrtSize = convert(path.string(), dir / "x.hrt").size();
    std::printf("[binary] %s: %zu bytes of XML, %zu compiled (%.1f%%)\n", path.filename().c_str(), xmlSize, hrtSize,
                100.0 * static_cast<double>(hrtSize) / static_cast<double>(xmlSize));
    EXPECT_LE(hrtSize * 4, xmlSize) << path;
  }
}

binary::Image imageFrom(const std::string& bytes) {
  auto buffer = binary::allocateImage(bytes.size());
  std::memcpy(buffer.get(), bytes.data(), bytes.size());
  return binary::Image{buffer, bytes.size()};
}

Result<Project> open(const std::string& bytes) { return binary::openImage(imageFrom(bytes), "t.hrt", LoadLimits{}); }

TEST(BinaryFile, NewerMajorVersionIsRefusedNamingBothVersions) {
  TempDir dir;
  std::string bytes = convert(kDemo, dir / "demo.hrt");
  const uint16_t major = binary::kMajorVersion + 1;
  std::memcpy(bytes.data() + 8, &major, 2);
  Result<Project> p = open(bytes);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().where.offset, 8);
  const std::string m = p.error().message;
  EXPECT_NE(m.find("version " + std::to_string(major) + "." + std::to_string(binary::kMinorVersion)), std::string::npos) << m;
  EXPECT_NE(m.find("reads version " + std::to_string(binary::kMajorVersion)), std::string::npos) << m;
  EXPECT_NE(m.find("newer"), std::string::npos) << m;
}

TEST(BinaryFile, NewerMinorVersionWithAnUnknownSectionIsReadable) {
  TempDir dir;
  std::string bytes = convert(kDemo, dir / "demo.hrt");
  binary::FileHeader h;
  std::memcpy(&h, bytes.data(), sizeof h);
  std::vector<binary::SectionEntry> table(h.sectionCount);
  std::memcpy(table.data(), bytes.data() + h.sectionTableOffset, table.size() * sizeof(binary::SectionEntry));
  // A later minor version adds a section: its data and a longer table go at the end.
  const std::string extra = "data only a newer reader understands";
  bytes.resize((bytes.size() + 15) / 16 * 16);
  table.push_back({999, 1, bytes.size(), extra.size()});
  bytes += extra;
  bytes.resize((bytes.size() + 15) / 16 * 16);
  h.sectionTableOffset = bytes.size();
  bytes.append(reinterpret_cast<const char*>(table.data()), table.size() * sizeof(binary::SectionEntry));
  h.sectionCount = static_cast<uint32_t>(table.size());
  h.minor = binary::kMinorVersion + 1;
  h.fileSize = bytes.size();
  std::memcpy(bytes.data(), &h, sizeof h);
  Result<Project> p = open(bytes);
  ASSERT_TRUE(p) << p.error().toString();
  EXPECT_EQ(p->clips.size(), 4u);
}

// Format 1.0 placed loose sprites at +centre; such files are refused with a way out, while 1.0
// files of sheet exports, whose meaning did not change, still open.
TEST(BinaryFile, MinorVersionZeroIsRefusedOnlyForLooseSprites) {
  TempDir dir;
  auto asMinorZero = [](std::string bytes) {
    binary::FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof h);
    h.minor = 0;
    std::memcpy(bytes.data(), &h, sizeof h);
    return bytes;
  };
  const std::string loose = convert(kLooseDemo, dir / "loose.hrt");
  Result<Project> refused = open(asMinorZero(loose));
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().where.offset, 10);
  EXPECT_NE(refused.error().message.find("convert the export again"), std::string::npos) << refused.error().message;
  EXPECT_TRUE(open(loose));

  Result<Project> sheets = open(asMinorZero(convert(kDemo, dir / "demo.hrt")));
  EXPECT_TRUE(sheets) << sheets.error().toString();
}

TEST(BinaryFile, LooseSpriteDemoGivesTheSamePoses) { expectSamePoses(kLooseDemo); }

TEST(BinaryFile, EveryPrefixIsRejectedWithAnOffset) {
  TempDir dir;
  const std::string bytes = convert(kDemo, dir / "demo.hrt");
  for (size_t n = 0; n < bytes.size(); ++n) {
    Result<Project> p = open(bytes.substr(0, n));
    ASSERT_FALSE(p) << "prefix of " << n << " bytes was accepted";
    ASSERT_GE(p.error().where.offset, 0);
    ASSERT_EQ(p.error().where.file, "t.hrt");
  }
}

TEST(BinaryFile, PrefixesOfLargerFilesAreRejected) {
  const fs::path wishling = fs::path(testing::samplesDir()) / "wishling";
  if (!fs::exists(wishling)) GTEST_SKIP() << wishling << " not found";
  TempDir dir;
  const std::string bytes = convert(wishling.string(), dir / "w.hrt");
  for (size_t k = 0; k < 300; ++k) {
    const size_t n = bytes.size() * k / 300;
    EXPECT_FALSE(open(bytes.substr(0, n))) << n;
  }
}

// Whatever verifies must evaluate without crashing: the verifier guards every index eval uses.
void evaluateAll(const Project& p) {
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    for (double f : {0.0, 1.0, 2.5, static_cast<double>(p.clips[c].length)}) pose.evaluate(f);
  }
}

TEST(BinaryFile, RandomByteFlipsNeverCrash) {
  TempDir dir;
  const std::string bytes = convert(kDemo, dir / "demo.hrt");
  std::mt19937 rng(42);
  int accepted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string damaged = bytes;
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < flips; ++k) damaged[rng() % damaged.size()] ^= static_cast<char>(1u << (rng() % 8));
    if (trial % 10 == 0) damaged.resize(rng() % damaged.size());
    Result<Project> p = open(damaged);
    if (p) {
      ++accepted;
      evaluateAll(*p);
    }
  }
  std::printf("[binary] %d of 3000 damaged files verified (their damage is in values, not structure)\n", accepted);
}

TEST(BinaryFile, ReferencedTexturesResolveFromAnotherFolder) {
  TempDir dir;
  fs::create_directories(dir.path() / "out" / "deeper");
  const std::string out = (dir.path() / "out" / "deeper" / "demo.hrt").string();
  convert(kDemo, out);
  auto compiled = load(out);
  auto xml = load(kDemo);
  ASSERT_TRUE(compiled && xml);
  EXPECT_EQ(fs::weakly_canonical(compiled->origin), fs::weakly_canonical(kDemo));
  Result<SheetPixels> a = loadSheetPixels(*compiled, 0);
  Result<SheetPixels> b = loadSheetPixels(*xml, 0);
  ASSERT_TRUE(a && b) << (a ? b.error().toString() : a.error().toString());
  EXPECT_EQ(a->rgba, b->rgba);
}

TEST(BinaryFile, EmbeddedTexturesNeedNoExport) {
  TempDir dir;
  const std::string out = dir / "demo.hrt";
  convert(kDemo, out, true);
  auto compiled = load(out);
  auto xml = load(kDemo);
  ASSERT_TRUE(compiled && xml);
  Project copy = *compiled;
  copy.origin = "/nonexistent";   // textures must come from the file itself
  for (Index s = 0; s < xml->sheets.size(); ++s) {
    Result<SheetPixels> a = loadSheetPixels(copy, s);
    Result<SheetPixels> b = loadSheetPixels(*xml, s);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->width, b->width);
    EXPECT_EQ(a->rgba, b->rgba);
  }
}

TEST(BinaryFile, PackedLooseSpritesEmbedAsSheets) {
  const fs::path manhole = fs::path(testing::samplesDir()) / "tbg_carcity_manhole";
  if (!fs::exists(manhole)) GTEST_SKIP() << manhole << " not found";
  TempDir dir;
  convert(manhole.string(), dir / "m.hrt", true);
  auto compiled = load(dir / "m.hrt");
  auto xml = load(manhole.string());
  ASSERT_TRUE(compiled && xml);
  Result<SheetPixels> a = loadSheetPixels(*compiled, 0);
  Result<SheetPixels> b = loadSheetPixels(*xml, 0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->rgba, b->rgba);
}

TEST(BinaryFile, FailedWritesLeaveNothingBehindAndKeepTheOldFile) {
  TempDir dir;
  auto project = load(kDemo);
  ASSERT_TRUE(project);
  // A folder that does not exist: an error naming the path, and nothing is created.
  Status s = writeCompiledProject(*project, dir / "missing/demo.hrt", {});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().toString().find("missing/demo.hrt"), std::string::npos) << s.error().toString();
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
  // An existing file survives a conversion that fails (embedding textures that cannot be read).
  const std::string out = dir / "demo.hrt";
  testing::writeFile(out, "previous contents");
  Project broken = *project;
  broken.origin = (dir.path() / "no-such-export").string();
  ConvertOptions embed;
  embed.embedTextures = true;
  EXPECT_FALSE(writeCompiledProject(broken, out, embed));
  EXPECT_EQ(testing::readFile(out), "previous contents");
  // The target is a folder: the rename fails after the data was written; no temporary remains.
  fs::create_directories(dir.path() / "taken.hrt");
  EXPECT_FALSE(writeCompiledProject(*project, dir / "taken.hrt", {}));
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace hrt
