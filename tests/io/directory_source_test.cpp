#include "io/directory_source.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "io/export_source.hpp"
#include "io/io_test_helpers.hpp"
#include "model/relative_path.hpp"

namespace hrt::io {
namespace {

using hrt::testing::TempDir;
using hrt::testing::writeFile;

std::unique_ptr<ExportSource> openOrDie(const std::string& path, const LoadLimits& limits = {}) {
  auto source = openExport(path, limits);
  if (!source) ADD_FAILURE() << source.error().toString();
  return source ? std::move(source).value() : nullptr;
}

TEST(IoRelativePath, NormalisesAndRefusesEscapes) {
  EXPECT_EQ(model::normalizeRelativePath("a/b.xml"), "a/b.xml");
  EXPECT_EQ(model::normalizeRelativePath("./a//b/"), "a/b");
  EXPECT_EQ(model::normalizeRelativePath("a\\b"), "a/b");
  EXPECT_EQ(model::normalizeRelativePath(""), "");
  EXPECT_EQ(model::normalizeRelativePath("."), "");
  EXPECT_EQ(model::normalizeRelativePath("a..b/c.."), "a..b/c..");  // only whole '..' components
  EXPECT_FALSE(model::normalizeRelativePath("../x"));
  EXPECT_FALSE(model::normalizeRelativePath("a/../../x"));
  EXPECT_FALSE(model::normalizeRelativePath("a\\..\\x"));
  EXPECT_FALSE(model::normalizeRelativePath("/etc/passwd"));
  EXPECT_FALSE(model::normalizeRelativePath("\\x"));
  EXPECT_FALSE(model::normalizeRelativePath("C:/x"));
  EXPECT_FALSE(model::normalizeRelativePath(std::string("a\0b", 3)));
}

TEST(IoDirectorySource, ReadsFiles) {
  TempDir dir;
  writeFile(dir.path() / "stage.xml", "<stages/>");
  writeFile(dir.path() / "sprites/s/r/a.png", std::string("\0\1\2", 3));
  auto source = openOrDie(dir.str());
  ASSERT_TRUE(source);
  EXPECT_EQ(source->description(), dir.str());
  auto text = source->read("stage.xml");
  ASSERT_TRUE(text) << text.error().toString();
  EXPECT_EQ(*text, "<stages/>");
  auto binary = source->read("./sprites//s/r/a.png");
  ASSERT_TRUE(binary);
  EXPECT_EQ(*binary, std::string("\0\1\2", 3));
  EXPECT_TRUE(source->exists("stage.xml"));
  EXPECT_TRUE(source->exists("sprites/s/r/a.png"));
  EXPECT_FALSE(source->exists("sprites"));  // folders are not files
  EXPECT_FALSE(source->exists("nothing.xml"));
}

TEST(IoDirectorySource, MissingFileNamesFileAndFolder) {
  TempDir dir;
  auto source = openOrDie(dir.str());
  ASSERT_TRUE(source);
  auto r = source->read("stage.xml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "stage.xml");
  EXPECT_EQ(r.error().toString(), "stage.xml: file not found in " + dir.str());
}

TEST(IoDirectorySource, ListsFilesAndFoldersSorted) {
  TempDir dir;
  writeFile(dir.path() / "sprites/b/x.png", "x");
  writeFile(dir.path() / "sprites/a/y.png", "y");
  writeFile(dir.path() / "sprites/z.txt", "z");
  writeFile(dir.path() / "sprites/c.txt", "c");
  writeFile(dir.path() / "stage.xml", "s");
  auto source = openOrDie(dir.str());
  ASSERT_TRUE(source);
  EXPECT_EQ(source->listDirs("sprites"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(source->listFiles("sprites"), (std::vector<std::string>{"c.txt", "z.txt"}));
  EXPECT_EQ(source->listFiles(""), (std::vector<std::string>{"stage.xml"}));
  EXPECT_EQ(source->listDirs(""), (std::vector<std::string>{"sprites"}));
  EXPECT_TRUE(source->listFiles("absent").empty());
  EXPECT_TRUE(source->listDirs("../").empty());
}

// The source's contract, which the fuzzed archive reader broke: every listed file exists.
TEST(IoDirectorySource, ListsOnlyNamesItCanOpenAgain) {
  TempDir dir;
  writeFile(dir.path() / "stage.xml", "s");
  writeFile(dir.path() / "C:drive.png", "c");         // at the root, "C:" reads as a drive letter
  writeFile(dir.path() / "sprites/C:fine.png", "f");  // below it, not
  writeFile(dir.path() / "sprites/back\\slash.png", "b");  // read as back/slash.png
  auto source = openOrDie(dir.str());
  ASSERT_TRUE(source);
  EXPECT_EQ(source->listFiles(""), (std::vector<std::string>{"stage.xml"}));
  EXPECT_EQ(source->listFiles("sprites"), (std::vector<std::string>{"C:fine.png"}));
  for (const std::string& folder : {std::string(), std::string("sprites")}) {
    for (const std::string& file : source->listFiles(folder))
      EXPECT_TRUE(source->exists(model::joinPath(folder, file))) << file;
  }
}

TEST(IoDirectorySource, RefusesPathsOutsideTheExport) {
  TempDir dir;
  writeFile(dir.path() / "export/stage.xml", "s");
  writeFile(dir.path() / "secret.txt", "secret");
  auto source = openOrDie(dir / "export");
  ASSERT_TRUE(source);
  for (const std::string& path :
       std::vector<std::string>{"../secret.txt", "a/../../secret.txt", dir / "secret.txt"}) {
    auto r = source->read(path);
    ASSERT_FALSE(r) << path;
    EXPECT_EQ(r.error().where.file, path);
    EXPECT_NE(r.error().message.find("refused"), std::string::npos) << r.error().message;
    EXPECT_FALSE(source->exists(path));
  }
}

TEST(IoDirectorySource, ReadingAFolderOrFifoIsAnError) {
  TempDir dir;
  writeFile(dir.path() / "sprites/a.png", "a");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  auto source = openOrDie(dir.str());
  ASSERT_TRUE(source);
  auto folder = source->read("sprites");
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().toString(), "sprites: is a folder, not a file");
  auto fifo = source->read("pipe");  // must not block waiting for a writer
  ASSERT_FALSE(fifo);
  EXPECT_EQ(fifo.error().toString(), "pipe: not a regular file");
}

TEST(IoDirectorySource, EnforcesFileAndTotalLimits) {
  TempDir dir;
  writeFile(dir.path() / "big.xml", std::string(200, 'x'));
  writeFile(dir.path() / "a.xml", std::string(60, 'a'));
  writeFile(dir.path() / "b.xml", std::string(60, 'b'));
  LoadLimits limits;
  limits.maxFileBytes = 100;
  limits.maxTotalBytes = 100;
  auto source = openOrDie(dir.str(), limits);
  ASSERT_TRUE(source);
  auto big = source->read("big.xml");
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().toString(), "big.xml: file is 200 bytes, more than the limit of 100");
  ASSERT_TRUE(source->read("a.xml"));
  auto second = source->read("b.xml");  // 60 + 60 > 100
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().where.file, "b.xml");
  EXPECT_NE(second.error().message.find("limit of 100 bytes read from one export"),
            std::string::npos);
}

TEST(IoOpenExport, ExplainsWhatItCannotOpen) {
  TempDir dir;
  auto missing = openExport(dir / "nothing", {});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().toString(), dir / "nothing" + ": no such folder or file");

  writeFile(dir.path() / "Manhole.tbg", "<?xml version='1.0'?>");
  auto text = openExport(dir / "Manhole.tbg", {});
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().where.file, dir / "Manhole.tbg");
  EXPECT_EQ(text.error().message.rfind("not a ZIP archive (it starts with bytes 3c 3f 78 6d", 0),
            0u)
      << text.error().message;

  writeFile(dir.path() / "empty.tbg", "");
  auto empty = openExport(dir / "empty.tbg", {});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("<empty file>"), std::string::npos);
}

}  // namespace
}  // namespace hrt::io

namespace hrt::io {
namespace {

// readHead gives a file's first bytes from a folder and from an archive alike, inflating no more.
TEST(IoExportSource, ReadHeadGivesTheFirstBytesOfFoldersAndArchives) {
  TempDir dir;
  std::string big(200000, 'x');
  big.replace(0, 5, "first");
  writeFile(dir / "export/stage.xml", "<stages/>");
  writeFile(dir / "export/big.bin", big);
  hrt::testing::writeZip(dir / "export.tbg", {{"stage.xml", "<stages/>", false}, {"big.bin", big, true}});
  for (const std::string& path : {dir / "export", dir / "export.tbg"}) {
    SCOPED_TRACE(path);
    auto source = openOrDie(path);
    ASSERT_TRUE(source);
    Result<std::string> head = source->readHead("big.bin", 5);
    ASSERT_TRUE(head) << head.error().toString();
    EXPECT_EQ(*head, "first");
    Result<std::string> whole = source->readHead("stage.xml", 64);   // shorter than asked: all of it
    ASSERT_TRUE(whole);
    EXPECT_EQ(*whole, "<stages/>");
    EXPECT_FALSE(source->readHead("missing.bin", 5));
    EXPECT_FALSE(source->readHead("../export/big.bin", 5));
    EXPECT_EQ(source->read("big.bin").value(), big);
  }
}

}  // namespace
}  // namespace hrt::io
