// libFuzzer target: a .tbg (ZIP) archive held in memory. io::openZipMemory indexes it (names,
// duplicates, the export root); then every file of every folder is listed and read, and the loose
// sprites/ layout is read from it as the loader would (listDirs, listFiles, crop files, PNG
// headers, sheet packing).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "compile/loose_sprites.hpp"
#include "fuzz_support.hpp"
#include "model/relative_path.hpp"
#include "io/zip_source.hpp"

namespace {

using namespace hrt;

constexpr int kMaxDepth = 16;

void readTree(io::ExportSource& source, const std::string& dir, int depth, size_t& checksum) {
  for (const std::string& file : source.listFiles(dir)) {
    const std::string path = model::joinPath(dir, file);
    if (!source.exists(path)) __builtin_trap();   // a listed file must exist
    Result<std::string> bytes = source.read(path);
    if (bytes) checksum += bytes->size();
  }
  if (depth >= kMaxDepth) return;
  for (const std::string& sub : source.listDirs(dir)) readTree(source, model::joinPath(dir, sub), depth + 1, checksum);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const LoadLimits limits = [] {
    LoadLimits l = fuzz::fuzzLimits();
    l.maxImageSide = 512;
    return l;
  }();
  Result<std::unique_ptr<io::ExportSource>> source =
      io::openZipMemory(std::string(fuzz::asText(data, size)), "fuzz.tbg", limits);
  if (!source) return 0;
  size_t checksum = 0;
  readTree(**source, "", 0, checksum);
  Diagnostics diagnostics;
  Result<xml::SpriteSheetFile> loose = compile::readLooseSprites(**source, limits, diagnostics);
  (void)loose;
  fuzz::keep(static_cast<double>(checksum));
  return 0;
}
