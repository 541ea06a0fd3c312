#include "io/zip_source.hpp"

#include <gtest/gtest.h>

#include <random>

#include "io/export_source.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt::io {
namespace {

using hrt::testing::buildZip;
using hrt::testing::TempDir;
using hrt::testing::writeFile;
using hrt::testing::ZipEntry;

std::unique_ptr<ExportSource> openBytes(std::string bytes, const LoadLimits& limits = {}) {
  auto source = openZipMemory(std::move(bytes), "test.tbg", limits);
  if (!source) ADD_FAILURE() << source.error().toString();
  return source ? std::move(source).value() : nullptr;
}

// Same-length substitution in the raw archive (names appear in the local and central headers).
std::string replaceAll(std::string bytes, const std::string& from, const std::string& to) {
  EXPECT_EQ(from.size(), to.size());
  size_t count = 0;
  for (size_t at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1)) {
    bytes.replace(at, from.size(), to);
    ++count;
  }
  EXPECT_GT(count, 0u);
  return bytes;
}

void putLe32(std::string& bytes, size_t at, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

const std::vector<ZipEntry> kSmallExport = {
    {"stage.xml", "<stages><stage name='a'/></stages>", false},
    {"skeleton.xml", std::string(3000, 's'), true},
    {"sprites/sheet/res/a.png", std::string("\x89PNG\0\1", 6), false},
    {"sprites/sheet/res/a.png.sprite", "<crop/>", true},
};

TEST(IoZipSource, ReadsStoredAndDeflatedEntries) {
  auto source = openBytes(buildZip(kSmallExport));
  ASSERT_TRUE(source);
  EXPECT_EQ(source->description(), "test.tbg");
  for (const ZipEntry& e : kSmallExport) {
    auto r = source->read(e.name);
    ASSERT_TRUE(r) << r.error().toString();
    EXPECT_EQ(*r, e.data) << e.name;
    EXPECT_TRUE(source->exists(e.name));
  }
  EXPECT_FALSE(source->exists("sprites"));
  auto missing = source->read("animation.xml");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().toString(), "animation.xml: file not found in test.tbg");
}

TEST(IoZipSource, ListsFilesAndImpliedFolders) {
  std::vector<ZipEntry> entries = kSmallExport;
  entries.push_back({"audio/", "", false});  // an explicit, empty folder entry
  entries.push_back({"sprites/other/r2/b.png", "b", false});
  auto source = openBytes(buildZip(entries));
  ASSERT_TRUE(source);
  EXPECT_EQ(source->listFiles(""), (std::vector<std::string>{"skeleton.xml", "stage.xml"}));
  EXPECT_EQ(source->listDirs(""), (std::vector<std::string>{"sprites"}));  // audio/ has no files
  EXPECT_EQ(source->listDirs("sprites"), (std::vector<std::string>{"other", "sheet"}));
  EXPECT_EQ(source->listDirs("sprites/"), (std::vector<std::string>{"other", "sheet"}));
  EXPECT_EQ(source->listFiles("sprites/sheet/res"),
            (std::vector<std::string>{"a.png", "a.png.sprite"}));
  EXPECT_TRUE(source->listFiles("sprites").empty());
  EXPECT_TRUE(source->listFiles("nothing").empty());
  EXPECT_TRUE(source->listDirs("../sprites").empty());
}

TEST(IoZipSource, FindsTheExportInsideOneTopLevelFolder) {
  std::vector<ZipEntry> entries;
  for (const ZipEntry& e : kSmallExport)
    entries.push_back({"Manhole/" + e.name, e.data, e.deflate});
  entries.push_back({"__MACOSX/Manhole/._stage.xml", "junk", false});
  auto source = openBytes(buildZip(entries));
  ASSERT_TRUE(source);
  auto stage = source->read("stage.xml");
  ASSERT_TRUE(stage) << stage.error().toString();
  EXPECT_EQ(*stage, kSmallExport[0].data);
  EXPECT_EQ(source->listDirs(""), (std::vector<std::string>{"sprites"}));
  EXPECT_FALSE(source->exists("Manhole/stage.xml"));
}

TEST(IoZipSource, RefusesSeveralExports) {
  auto r = openZipMemory(buildZip({{"a/stage.xml", "a"}, {"b/stage.xml", "b"}}), "two.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "two.tbg");
  EXPECT_NE(r.error().message.find("several exports"), std::string::npos);
}

TEST(IoZipSource, RefusesDotDotEntries) {
  // Written as "xx/evil.xml", then renamed in the raw bytes so libzip's writer cannot object.
  const std::string bytes =
      replaceAll(buildZip({{"stage.xml", "s"}, {"xx/evil.xml", "e"}}), "xx/evil", "../evil");
  auto r = openZipMemory(bytes, "evil.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().toString(),
            "evil.tbg: archive entry '../evil.xml' has an absolute path or a '..' component; "
            "refused; the entry starts at byte " + std::to_string(bytes.find("PK\x03\x04", 4)) + " of the archive");
  const std::string inner =
      replaceAll(buildZip({{"stage.xml", "s"}, {"a/xx/b.xml", "e"}}), "a/xx/b", "a/../b");
  EXPECT_FALSE(openZipMemory(inner, "evil.tbg", {}));
}

// Found by fuzz_tbg_zip: "Manhole/C:x" passed as an archive name, but inside the export it was
// "C:x", listed by listFiles("") while exists() and read() refused it as a drive letter.
TEST(IoZipSource, RefusesADriveLetterInsideTheExportFolder) {
  const std::string bytes = buildZip({{"Manhole/stage.xml", "s"}, {"Manhole/C:x.png", "c"}});
  auto r = openZipMemory(bytes, "drive.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().toString(),
            "drive.tbg: archive entry 'Manhole/C:x.png' is 'C:x.png' inside the export, which starts with a "
            "drive letter; refused; the entry starts at byte " + std::to_string(bytes.find("PK\x03\x04", 4)) +
                " of the archive");
  // Deeper down it is an ordinary name, and it is listed and read like one.
  auto deep = openBytes(buildZip({{"Manhole/stage.xml", "s"}, {"Manhole/sprites/C:x.png", "c"}}));
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->listFiles("sprites"), (std::vector<std::string>{"C:x.png"}));
  EXPECT_TRUE(deep->exists("sprites/C:x.png"));
}

TEST(IoZipSource, RefusesAbsoluteEntries) {
  const std::string bytes = replaceAll(buildZip({{"stage.xml", "s"}, {"xetc/passwd", "e"}}),
                                       "xetc/passwd", "/etc/passwd");
  auto r = openZipMemory(bytes, "abs.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "abs.tbg");
  EXPECT_NE(r.error().message.find("'/etc/passwd'"), std::string::npos);
}

TEST(IoZipSource, RefusesDuplicateNames) {
  const std::string bytes =
      replaceAll(buildZip({{"stage.xml", "s"}, {"stage.xmm", "t"}}), "stage.xmm", "stage.xml");
  auto r = openZipMemory(bytes, "dup.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("twice"), std::string::npos);
}

TEST(IoZipSource, RefusesTooManyEntries) {
  std::vector<ZipEntry> entries;
  for (int i = 0; i < 11; ++i) entries.push_back({"f" + std::to_string(i), "x"});
  LoadLimits limits;
  limits.maxArchiveEntries = 10;
  auto r = openZipMemory(buildZip(entries), "many.tbg", limits);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().toString(), "many.tbg: archive has 11 entries, more than the limit of 10");
  limits.maxArchiveEntries = 11;
  EXPECT_TRUE(openZipMemory(buildZip(entries), "many.tbg", limits));
}

TEST(IoZipSource, RefusesAnEntryDeclaredLargerThanTheCap) {
  LoadLimits limits;
  limits.maxFileBytes = 1000;
  auto source =
      openBytes(buildZip({{"stage.xml", "s"}, {"big.xml", std::string(5000, 'b'), true}}), limits);
  ASSERT_TRUE(source);
  auto r = source->read("big.xml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().toString(),
            "big.xml: archive entry is 5000 bytes, more than the limit of 1000");
  EXPECT_TRUE(source->read("stage.xml"));
}

TEST(IoZipSource, DoesNotTrustTheDeclaredSize) {
  // A deflated entry of 50000 bytes whose headers claim 10: reading must stop near the cap.
  std::string bytes = buildZip({{"stage.xml", "s"}, {"big.xml", std::string(50000, 'b'), true}});
  const size_t local = bytes.find("big.xml") - 30;  // name follows the 30-byte local header
  ASSERT_EQ(bytes.compare(local, 4, "PK\x03\x04"), 0);
  putLe32(bytes, local + 22, 10);
  const size_t central = bytes.rfind("big.xml") - 46;
  ASSERT_EQ(bytes.compare(central, 4, "PK\x01\x02"), 0);
  putLe32(bytes, central + 24, 10);
  LoadLimits limits;
  limits.maxFileBytes = 1000;
  auto source = openBytes(bytes, limits);
  ASSERT_TRUE(source);
  auto r = source->read("big.xml");
  ASSERT_FALSE(r);  // either libzip notices, or the cap stops the read
  EXPECT_EQ(r.error().where.file, "big.xml");
}

TEST(IoZipSource, EnforcesTheTotalLimit) {
  LoadLimits limits;
  limits.maxTotalBytes = 5000;
  auto source = openBytes(buildZip(kSmallExport), limits);
  ASSERT_TRUE(source);
  ASSERT_TRUE(source->read("skeleton.xml"));  // 3000
  ASSERT_TRUE(source->read("stage.xml"));
  auto again = source->read("skeleton.xml");  // 6000+ > 5000
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("bytes read from one export"), std::string::npos);
}

TEST(IoZipSource, CorruptEntryDataNamesEntryAndArchive) {
  // Stored data is visible in the raw bytes: flip it and the CRC check must fail.
  const std::string bytes =
      replaceAll(buildZip({{"stage.xml", "hello world, stored"}}), "hello", "jello");
  auto source = openBytes(bytes);
  ASSERT_TRUE(source);
  auto r = source->read("stage.xml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "stage.xml");
  EXPECT_NE(r.error().message.find("in test.tbg"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("CRC"), std::string::npos) << r.error().message;
}

TEST(IoZipSource, EveryTruncationIsAnError) {
  const std::string bytes = buildZip(kSmallExport);
  for (size_t n = 0; n < bytes.size(); ++n) {
    auto r = openZipMemory(bytes.substr(0, n), "cut.tbg", {});
    if (!r) {
      EXPECT_EQ(r.error().where.file, "cut.tbg");
      continue;
    }
    // Should a prefix ever open, every read must still be safe.
    for (const ZipEntry& e : kSmallExport) (void)(*r)->read(e.name);
    ADD_FAILURE() << "a " << n << "-byte prefix of a " << bytes.size() << "-byte archive opened";
  }
}

TEST(IoZipSource, RandomByteFlipsNeverCrash) {
  const std::string bytes = buildZip(kSmallExport);
  std::mt19937 rng(1234);
  int opened = 0, failedReads = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string damaged = bytes;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      damaged[rng() % damaged.size()] ^= static_cast<char>(1 + rng() % 255);
    }
    auto r = openZipMemory(damaged, "flip.tbg", {});
    if (!r) {
      EXPECT_FALSE(r.error().message.empty());
      continue;
    }
    ++opened;
    ExportSource& source = **r;
    for (const std::string& dir : source.listDirs("sprites")) (void)source.listFiles(dir);
    for (const std::string& name : source.listFiles("")) failedReads += source.read(name) ? 0 : 1;
    for (const ZipEntry& e : kSmallExport) failedReads += source.read(e.name) ? 0 : 1;
  }
  EXPECT_GT(opened, 0);
  EXPECT_GT(failedReads, 0);
}

TEST(IoOpenExport, OpensArchivesByContent) {
  TempDir dir;
  hrt::testing::writeZip(dir / "Manhole.dat", kSmallExport);  // any extension
  auto source = openExport(dir / "Manhole.dat", {});
  ASSERT_TRUE(source) << source.error().toString();
  EXPECT_EQ((*source)->description(), dir / "Manhole.dat");
  auto stage = (*source)->read("stage.xml");
  ASSERT_TRUE(stage);
  EXPECT_EQ(*stage, kSmallExport[0].data);
  auto missing = (*source)->read("animation.xml");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().toString(), "animation.xml: file not found in " + dir / "Manhole.dat");
}

TEST(IoOpenExport, TruncatedArchiveFileNamesTheArchive) {
  TempDir dir;
  const std::string bytes = buildZip(kSmallExport);
  writeFile(dir.path() / "Manhole.tbg", bytes.substr(0, bytes.size() / 2));
  auto r = openExport(dir / "Manhole.tbg", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, dir / "Manhole.tbg");
  EXPECT_NE(r.error().message.find("not a ZIP archive, or truncated: no end-of-central-directory record before byte " + std::to_string(bytes.size() / 2)), std::string::npos)
      << r.error().message;
}

}  // namespace
}  // namespace hrt::io
