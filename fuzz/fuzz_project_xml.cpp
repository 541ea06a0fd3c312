// libFuzzer target: the whole XML path, from the five files to evaluated clips.
//
// The input is an export in the container format of fuzz_support.hpp (splitContainer): sections
// separated by lines "--8<--", in the order stage.xml, skeleton.xml, animation.xml,
// drawingAnimation.xml, spriteSheets.xml, and further files named by "--8<-- PATH" separators.
// The files go into a MemorySource, and the input is then loaded as hrt::loadProject loads a
// folder (compile/load_project.cpp, which can only open paths): the four required readers,
// spriteSheets.xml or else the loose sprites/ layout, sheet sizes from the sheet PNGs, then
// compile::compileProject and binary::packProject. On top of the loader it
//   - decodes every sheet PNG present and assembles every packed loose-sprite sheet (as
//     validateExport does), and
//   - for a sheet that states no size and whose PNG is absent, leaves the size unknown (0 × 0)
//     instead of stopping, so that the compiler and the evaluator see more inputs.
// Every project that compiles must verify as a compiled image (checkImageRoundTrip), and every
// clip is evaluated (exerciseProject): evaluation must not fail on anything that loads.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "binary/project_image.hpp"
#include "compile/loose_sprites.hpp"
#include "compile/project_compiler.hpp"
#include "fuzz_support.hpp"
#include "io/png.hpp"
#include "xml/readers.hpp"

namespace {

using namespace hrt;

template <class Doc, class Reader>
bool readRequired(fuzz::MemorySource& source, const char* file, Reader reader, const LoadLimits& limits,
                  Diagnostics& diagnostics, Doc& out) {
  Result<std::string> text = source.read(file);
  if (!text) return false;
  Result<Doc> doc = reader(*text, file, limits, diagnostics);
  if (!doc) return false;
  out = std::move(doc.value());
  return true;
}

std::optional<compile::ExportDocuments> readAll(fuzz::MemorySource& source, const LoadLimits& limits,
                                                Diagnostics& diagnostics) {
  compile::ExportDocuments docs;
  if (!readRequired(source, "stage.xml", xml::readStage, limits, diagnostics, docs.stage) ||
      !readRequired(source, "skeleton.xml", xml::readSkeletons, limits, diagnostics, docs.skeletons) ||
      !readRequired(source, "animation.xml", xml::readAnimations, limits, diagnostics, docs.animations) ||
      !readRequired(source, "drawingAnimation.xml", xml::readDrawingAnimations, limits, diagnostics,
                    docs.drawingAnimations)) {
    return std::nullopt;
  }
  if (source.exists("spriteSheets.xml")) {
    if (!readRequired(source, "spriteSheets.xml", xml::readSpriteSheets, limits, diagnostics, docs.spriteSheets)) {
      return std::nullopt;
    }
  } else {
    Result<xml::SpriteSheetFile> loose = compile::readLooseSprites(source, limits, diagnostics);
    if (!loose) return std::nullopt;
    docs.spriteSheets = std::move(loose.value());
    for (const xml::SpriteSheetDoc& sheet : docs.spriteSheets.sheets) {
      Result<io::Image> image = compile::assemblePackedSheet(source, sheet, limits);
      (void)image;
    }
  }
  for (xml::SpriteSheetDoc& sheet : docs.spriteSheets.sheets) {
    if (sheet.packed || !source.exists(sheet.filename)) continue;
    Result<std::string> bytes = source.read(sheet.filename);
    if (!bytes) return std::nullopt;
    Result<io::ImageSize> size = io::readPngSize(*bytes, sheet.filename);
    if (!size) return std::nullopt;
    Result<io::Image> image = io::decodePng(*bytes, sheet.filename, limits);
    (void)image;
    if (sheet.width && sheet.height) continue;   // a stated size wins, as in the loader
    sheet.width = size->width;
    sheet.height = size->height;
  }
  return docs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const LoadLimits limits = [] {
    LoadLimits l = fuzz::fuzzLimits();
    l.maxImageSide = 1024;   // packed sheets are assembled: at most 4 MB of pixels each (the demo's is 1024x512)
    return l;
  }();
  fuzz::MemorySource source(limits);
  fuzz::splitContainer(fuzz::asText(data, size), source);
  Diagnostics diagnostics;
  std::optional<compile::ExportDocuments> docs = readAll(source, limits, diagnostics);
  if (!docs) return 0;
  Result<ProjectData> compiled = compile::compileProject(*docs, limits, diagnostics);
  if (!compiled) return 0;
  const Project project = binary::packProject(compiled.value());
  fuzz::checkImageRoundTrip(project, limits, true);
  fuzz::keep(fuzz::exerciseProject(project));
  return 0;
}
