// hrt_import_read_archive_file: a file of a .tbg held in memory (the Godot addon reads an
// export's sounds this way, its project having been opened from the same bytes).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "hrt/hrt_import.h"
#include "io/io_test_helpers.hpp"

namespace hrt {
namespace {

std::string demoTbg() {
  testing::TempDir dir;
  const std::string path = dir / "demo.tbg";
  testing::zipFolder(HRT_SOURCE_DIR "/examples/demo", path, "", true);
  return testing::readFile(path);
}

TEST(CapiReadArchiveFile, ReadsASoundOfATbgInMemoryAsTheFolderHasIt) {
  const std::string tbg = demoTbg();
  const std::string want = testing::readFile(HRT_SOURCE_DIR "/examples/demo/audio/hop.wav");
  size_t size = 0;
  EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "demo.tbg", "audio/hop.wav", nullptr, 0, &size),
            HRT_ERROR_BUFFER_TOO_SMALL);
  ASSERT_EQ(size, want.size());
  std::vector<uint8_t> got(size);
  size_t again = 0;
  ASSERT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "demo.tbg", "audio/hop.wav", got.data(), got.size(),
                                         &again),
            HRT_OK)
      << hrt_last_error();
  EXPECT_EQ(again, want.size());
  EXPECT_EQ(std::string(got.begin(), got.end()), want);
  // A buffer one byte short still reports the size.
  EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "demo.tbg", "audio/hop.wav", got.data(),
                                         got.size() - 1, &again),
            HRT_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(again, want.size());
}

TEST(CapiReadArchiveFile, MissingFilesAndPathsLeavingTheExportAreErrors) {
  const std::string tbg = demoTbg();
  size_t size = 0;
  const std::pair<const char*, hrt_status> cases[] = {{"audio/none.wav", HRT_ERROR_NOT_FOUND},
                                                       {"../demo/stage.xml", HRT_ERROR_INVALID_ARGUMENT},
                                                       {"/etc/passwd", HRT_ERROR_INVALID_ARGUMENT},
                                                       {"audio/../../x", HRT_ERROR_INVALID_ARGUMENT},
                                                       {"", HRT_ERROR_INVALID_ARGUMENT}};
  for (const auto& [path, status] : cases) {
    hrt_clear_error();
    EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "demo.tbg", path, nullptr, 0, &size), status)
        << path << ": " << hrt_last_error();
    EXPECT_STRNE(hrt_last_error(), "") << path;
  }
}

TEST(CapiReadArchiveFile, BytesThatAreNotAnArchiveAreAnErrorNamingThem) {
  const std::string junk = "not a zip archive";
  size_t size = 0;
  EXPECT_EQ(hrt_import_read_archive_file(junk.data(), junk.size(), "junk.tbg", "audio/hop.wav", nullptr, 0, &size),
            HRT_ERROR_UNSUPPORTED);
  EXPECT_NE(std::string(hrt_last_error()).find("junk.tbg"), std::string::npos) << hrt_last_error();
  EXPECT_EQ(hrt_import_read_archive_file(junk.data(), 0, nullptr, "audio/hop.wav", nullptr, 0, &size),
            HRT_ERROR_UNSUPPORTED);
  // A truncated archive.
  const std::string tbg = demoTbg();
  EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size() / 2, "half.tbg", "audio/hop.wav", nullptr, 0, &size),
            HRT_ERROR_CORRUPT);
}

TEST(CapiReadArchiveFile, NullArgumentsAreErrorsNotCrashes) {
  const std::string tbg = demoTbg();
  size_t size = 0;
  EXPECT_EQ(hrt_import_read_archive_file(nullptr, 10, "x", "audio/hop.wav", nullptr, 0, &size),
            HRT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "x", nullptr, nullptr, 0, &size),
            HRT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(hrt_import_read_archive_file(tbg.data(), tbg.size(), "x", "audio/hop.wav", nullptr, 0, nullptr),
            HRT_ERROR_INVALID_ARGUMENT);
}

}  // namespace
}  // namespace hrt
