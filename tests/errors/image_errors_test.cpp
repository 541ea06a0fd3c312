// Error catalogue, sprite sheets and their PNGs (docs/errors.md). loadProject reads a sheet PNG
// only for a sheet that states no size; validateExport and loadSheetPixels (what a renderer
// calls) read every one. Each message names the file, the line or byte offset, and the problem.
#include <gtest/gtest.h>

#include "compile/load_source.hpp"
#include "errors/damaged_export.hpp"
#include "hrt/textures.hpp"

namespace hrt::testing {
namespace {

constexpr const char* kHdSheet = "spriteSheets/demo-hd.png";

// Index of the demo's hd sheet in a loaded project.
Index hdSheet(const Project& p) {
  for (Index s = 0; s < p.sheets.size(); ++s) {
    if (p.str(p.sheets[s].filename) == kHdSheet) return s;
  }
  ADD_FAILURE() << "the demo has no " << kHdSheet;
  return 0;
}

const Diagnostic* firstError(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Severity::Error) return &d;
  }
  return nullptr;
}

TEST(ErrorCatalogue, RectOutsideTheSheetNamesSpriteRectAndSheetSize) {
  DamagedExport e;
  const uint32_t line = e.replace("spriteSheets.xml", R"(rect="240,184,64,52")", R"(rect="1000,184,64,52")");
  Result<LoadedProject> loaded = e.load();
  ASSERT_FALSE(loaded);
  expectAt(loaded.error(), "spriteSheets.xml", line,
           "sprite '1-Hop_Hand_L-1.png' rect 1000,184,64,52 lies outside its 1024x512 sheet");
}

TEST(ErrorCatalogue, MissingSheetPng) {
  DamagedExport e;
  const uint32_t sheetLine = lineOf(e.read("spriteSheets.xml"), kHdSheet);
  e.remove(kHdSheet);
  // The sheet states its size, so loading needs no pixels; validation and rendering do.
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  Result<SheetPixels> pixels = loadSheetPixels(*loaded->project, hdSheet(*loaded->project));
  ASSERT_FALSE(pixels);
  EXPECT_EQ(pixels.error().toString(), std::string(kHdSheet) + ": file not found in " + e.root());

  const Diagnostics diagnostics = validateExport(e.root());
  const Diagnostic* error = firstError(diagnostics);
  ASSERT_NE(error, nullptr);
  expectAt(*error, "spriteSheets.xml", sheetLine, std::string("sheet 'demo' (hd): ") + kHdSheet + ": file not found");

  // A sheet without a stated size needs its PNG to load at all.
  e.replace("spriteSheets.xml", R"(width="1024" height="512" )", "");
  loaded = e.load();
  ASSERT_FALSE(loaded);
  expectAt(loaded.error(), "spriteSheets.xml", sheetLine, std::string(kHdSheet) + ": file not found");
}

TEST(ErrorCatalogue, CorruptSheetPngs) {
  const std::string good = DamagedExport().read(kHdSheet);
  ASSERT_GT(good.size(), 1000u);
  struct Case {
    const char* what;
    std::string bytes;
    int64_t offset;
    std::string problem;
  };
  // The demo's sheets are one IHDR, one IDAT and IEND (scripts/make_demo_export.py).
  std::string flipped = good;
  const size_t idat = good.find("IDAT") - 4;
  flipped[idat + 40] = static_cast<char>(flipped[idat + 40] ^ 0x55);   // inside the image data
  const std::vector<Case> cases = {
      {"not a PNG", "GIF89a, not a PNG at all", 0, "not a PNG file (no PNG signature)"},
      {"header cut", good.substr(0, 20), 20, "truncated PNG: 20 bytes, the header alone needs 29"},
      {"data cut", good.substr(0, good.size() / 2), static_cast<int64_t>(idat),
       "truncated PNG: chunk 'IDAT' at byte " + std::to_string(idat) + " holds"},
      {"data flipped", flipped, static_cast<int64_t>(idat),
       "corrupt PNG: chunk 'IDAT' at byte " + std::to_string(idat) + " fails its CRC check"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    DamagedExport e;
    e.write(kHdSheet, c.bytes);
    Result<LoadedProject> loaded = e.load();   // the sheet states its size: no pixels needed
    ASSERT_TRUE(loaded) << loaded.error().toString();
    Result<SheetPixels> pixels = loadSheetPixels(*loaded->project, hdSheet(*loaded->project));
    ASSERT_FALSE(pixels);
    expectAtByte(pixels.error(), kHdSheet, c.offset, c.problem);

    const Diagnostics diagnostics = validateExport(e.root());
    const Diagnostic* error = firstError(diagnostics);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->where.file, kHdSheet) << error->toString();
    EXPECT_EQ(error->where.offset, c.offset) << error->toString();
    EXPECT_TRUE(contains(error->toString(), c.problem)) << error->toString();
  }
}

TEST(ErrorCatalogue, CorruptImageDataWithValidChunksPointsAtTheFirstIdat) {
  DamagedExport e;
  std::string png = e.read(kHdSheet);
  // Damage the zlib stream, then repair the chunk's CRC: only the decoder can tell.
  const size_t idat = png.find("IDAT") - 4;
  const uint32_t length = static_cast<uint32_t>(static_cast<unsigned char>(png[idat])) << 24 |
                          static_cast<uint32_t>(static_cast<unsigned char>(png[idat + 1])) << 16 |
                          static_cast<uint32_t>(static_cast<unsigned char>(png[idat + 2])) << 8 |
                          static_cast<unsigned char>(png[idat + 3]);
  png[idat + 8] = 0x7f;   // the zlib header's method byte: no longer deflate
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = idat + 4; i < idat + 8 + length; ++i) {
    crc ^= static_cast<unsigned char>(png[i]);
    for (int k = 0; k < 8; ++k) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
  }
  crc ^= 0xFFFFFFFFu;
  for (int k = 0; k < 4; ++k) png[idat + 8 + length + static_cast<size_t>(k)] = static_cast<char>(crc >> (24 - 8 * k));
  e.write(kHdSheet, png);
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  Result<SheetPixels> pixels = loadSheetPixels(*loaded->project, hdSheet(*loaded->project));
  ASSERT_FALSE(pixels);
  expectAtByte(pixels.error(), kHdSheet, static_cast<int64_t>(idat),
               "the image data from the IDAT chunk at byte " + std::to_string(idat) + " does not decode");
}

}  // namespace
}  // namespace hrt::testing
