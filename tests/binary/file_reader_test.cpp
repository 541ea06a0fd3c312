// binary::openFileReader / readFileBytes: the libraries' file reads (a .hrt, a sheet beside it, a
// .tbg) take regular files only, and refuse anything else without waiting on it.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>

#include "binary/file_reader.hpp"
#include "hrt/open.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt {
namespace {

using testing::TempDir;

TEST(BinaryFileReader, ReadsARegularFileWithinItsLimit) {
  TempDir dir;
  testing::writeFile(dir / "a.png", "abc");
  Result<std::string> bytes = binary::readFileBytes(dir / "a.png", "sheet.png", 3);
  ASSERT_TRUE(bytes) << bytes.error().toString();
  EXPECT_EQ(*bytes, "abc");
  Result<std::string> over = binary::readFileBytes(dir / "a.png", "sheet.png", 2);
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().code, ErrorCode::Limit);
  EXPECT_EQ(over.error().where.file, "sheet.png");
}

TEST(BinaryFileReader, MissingFilesFoldersAndFifosAreErrors) {
  TempDir dir;
  Result<std::string> missing = binary::readFileBytes(dir / "none.png", "sheet.png", 100);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  Result<std::string> folder = binary::readFileBytes(dir.str(), "sheet.png", 100);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().code, ErrorCode::Io);
  // A FIFO without a writer: opened without blocking, then refused as not a regular file.
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  Result<std::string> fifo = binary::readFileBytes(dir / "pipe", "sheet.png", 100);
  ASSERT_FALSE(fifo);
  EXPECT_NE(fifo.error().toString().find("not a regular file"), std::string::npos) << fifo.error().toString();
  EXPECT_FALSE(compiledFileVersion(dir / "pipe").has_value());
  EXPECT_FALSE(openCompiledProject(dir / "pipe"));
}

}  // namespace
}  // namespace hrt
