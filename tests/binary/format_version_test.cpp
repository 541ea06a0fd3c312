// compiledFormatVersion / compiledFileVersion (hrt/open.hpp): what the CLI's `info` and
// `--version` print, through the public API.
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <string>

#include "binary/format.hpp"
#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/open.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt {
namespace {

TEST(FormatVersion, IsTheOneTheFormatDefines) {
  const FormatVersion v = compiledFormatVersion();
  EXPECT_EQ(v.major, binary::kMajorVersion);
  EXPECT_EQ(v.minor, binary::kMinorVersion);
}

TEST(FormatVersion, OfAConvertedFileIsTheLibrarysAndOfAnythingElseNone) {
  testing::TempDir dir;
  Result<LoadedProject> loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ASSERT_TRUE(writeCompiledProject(*loaded->project, dir / "demo.hrt", ConvertOptions{}));
  const std::optional<FormatVersion> v = compiledFileVersion(dir / "demo.hrt");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->major, compiledFormatVersion().major);
  EXPECT_EQ(v->minor, compiledFormatVersion().minor);

  // A file of a newer major still states its version (opening it is what refuses it).
  std::string bytes = testing::readFile(dir / "demo.hrt");
  binary::FileHeader header{};
  std::memcpy(&header, bytes.data(), sizeof header);
  header.major = static_cast<uint16_t>(binary::kMajorVersion + 1);
  std::memcpy(bytes.data(), &header, sizeof header);
  testing::writeFile(dir / "newer.hrt", bytes);
  ASSERT_TRUE(compiledFileVersion(dir / "newer.hrt").has_value());
  EXPECT_EQ(compiledFileVersion(dir / "newer.hrt")->major, binary::kMajorVersion + 1);

  testing::writeFile(dir / "empty.hrt", "");
  testing::writeFile(dir / "short.hrt", bytes.substr(0, sizeof header - 1));
  testing::writeFile(dir / "text.hrt", "<stage></stage>\n");
  for (const std::string& path : {dir / "empty.hrt", dir / "short.hrt", dir / "text.hrt", dir / "missing.hrt", dir.str(),
                                  std::string(HRT_SOURCE_DIR) + "/examples/demo", std::string(), std::string(5000, 'x')}) {
    EXPECT_FALSE(compiledFileVersion(path).has_value()) << path.substr(0, 80);
  }
}

}  // namespace
}  // namespace hrt
