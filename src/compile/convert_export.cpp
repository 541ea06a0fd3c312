// hrt convert: the compiled model written as one file, textures referenced or embedded.
#include <filesystem>
#include <new>
#include <string>

#include "binary/project_file.hpp"
#include "hrt/atomic_write.hpp"
#include "binary/project_image.hpp"
#include "compile/curve_sharing.hpp"
#include "compile/embed_sheets.hpp"
#include "compile/loose_sprites.hpp"
#include "hrt/convert.hpp"
#include "hrt/textures.hpp"
#include "image/png.hpp"

namespace hrt {

namespace {

// The sprites whose pixels sheet `sheetIndex` holds: those its page table names (a sheet split
// into pages, or a page), else those of its key table.
std::vector<Index> spritesHeldBy(const Project& p, Index sheetIndex) {
  std::vector<Index> out;
  for (Index s = 0; s < p.spriteTextures.size(); ++s) {
    if (p.spriteTextures[s] == sheetIndex) out.push_back(s);
  }
  if (!out.empty()) return out;
  const Sheet& sheet = p.sheets[sheetIndex];
  for (Index k = 0; k < sheet.spriteOfKey.count; ++k) {
    const Index s = p.spriteSlots[sheet.spriteOfKey.first + k];
    if (s != kNoIndex) out.push_back(s);
  }
  return out;
}

// The packed sheet's description, rebuilt from the model, for the assembler.
xml::SpriteSheetDoc packedSheetDoc(const Project& p, Index sheetIndex) {
  const Sheet& sheet = p.sheets[sheetIndex];
  xml::SpriteSheetDoc doc;
  doc.name = "sheet";
  doc.resolution = std::string(p.str(sheet.resolution));
  doc.width = sheet.width;
  doc.height = sheet.height;
  doc.packed = true;
  for (const Index s : spritesHeldBy(p, sheetIndex)) {
    const Sprite& sp = p.sprites[s];
    xml::SpriteDoc d;
    d.name = std::string(p.str(sp.name));
    d.x = sp.x;
    d.y = sp.y;
    d.w = sp.w;
    d.h = sp.h;
    d.rectValid = true;
    d.sourceImage = std::string(p.str(sp.sourceImage));
    d.sourceX = sp.sourceX;
    d.sourceY = sp.sourceY;
    doc.sprites.push_back(std::move(d));
  }
  return doc;
}

// A packed sheet's image (loose sprites, or a page of a split sheet), copied from its sources.
Result<image::Image> assembledSheet(const Project& p, Index sheetIndex, io::ExportSource* source,
                                 const LoadLimits& limits) {
  if (!source) return makeError(ErrorCode::Unsupported, "sprites", 0, "the project has no export to read its sprites from");
  return compile::assemblePackedSheet(*source, packedSheetDoc(p, sheetIndex), limits);
}

// The sheet's PNG file bytes: embedded, read from the export, or assembled and encoded.
Result<std::string> sheetPng(const Project& p, Index sheetIndex, io::ExportSource* source, const LoadLimits& limits) {
  const Sheet& sheet = p.sheets[sheetIndex];
  if (sheet.image.count) {
    return std::string(reinterpret_cast<const char*>(p.imageBytes.data() + sheet.image.first), sheet.image.count);
  }
  if (!source) {
    return makeError(ErrorCode::Unsupported, std::string(p.str(sheet.filename)), 0, "the project has no export to read textures from");
  }
  if (!sheet.packed) return source->read(std::string(p.str(sheet.filename)));
  Result<image::Image> image = assembledSheet(p, sheetIndex, source, limits);
  if (!image) return image.error();
  return image::encodePng(*image);
}

Result<std::unique_ptr<io::ExportSource>> openOrigin(const Project& p, const LoadLimits& limits) {
  if (p.origin.empty()) return std::unique_ptr<io::ExportSource>();
  return io::openExport(p.origin, limits);
}

}  // namespace

Status embedSheetImages(ProjectData& data, const Project& project, io::ExportSource* source, const LoadLimits& limits) {
  data.imageBytes.clear();
  for (Index s = 0; s < data.sheets.size(); ++s) {
    Result<std::string> png = sheetPng(project, s, source, limits);
    if (!png) return png.error();
    data.sheets[s].image = {static_cast<Index>(data.imageBytes.size()), static_cast<uint32_t>(png->size())};
    data.imageBytes.insert(data.imageBytes.end(), png->begin(), png->end());
  }
  return {};
}

namespace {

Status writeProject(const Project& project, const std::string& outPath, const ConvertOptions& options) {
  ProjectData data = binary::unpackProject(project);
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path outDir = fs::absolute(fs::path(outPath), ec).parent_path();
  if (!project.origin.empty()) {
    const fs::path origin = fs::absolute(project.origin, ec);
    data.textureRoot = fs::relative(origin, outDir, ec).generic_string();
    if (ec || data.textureRoot.empty()) data.textureRoot = origin.generic_string();
  }
  if (options.embedTextures) {
    Result<std::unique_ptr<io::ExportSource>> source = openOrigin(project, options.limits);
    if (!source) return source.error();
    if (Status s = embedSheetImages(data, project, source->get(), options.limits); !s) return s;
  }
  if (!options.keepCurveNames) compile::shareCurvesWithoutNames(data);
  const Project packed = binary::packProject(data);
  Result<Project> verified = binary::openImage(binary::imageOf(packed), outPath, options.limits);
  if (!verified) return verified.error();
  const binary::Image image = binary::imageOf(packed);
  return writeFileAtomically(outPath, std::string_view(reinterpret_cast<const char*>(image.bytes.get()), image.size));
}

Result<SheetPixels> sheetPixels(const Project& project, Index sheet, const LoadLimits& limits) {
  std::unique_ptr<io::ExportSource> source;
  if (project.sheets[sheet].image.count == 0) {
    Result<std::unique_ptr<io::ExportSource>> opened = openOrigin(project, limits);
    if (!opened) return opened.error();
    source = std::move(opened.value());
  }
  const Sheet& s = project.sheets[sheet];
  if (s.packed && s.image.count == 0) {
    // Assembled straight from the loose PNGs: encoding the sheet only to decode it again cost
    // most of a one-frame `hrt render` of a loose-sprite export, and rounded through straight alpha.
    Result<image::Image> image = assembledSheet(project, sheet, source.get(), limits);
    if (!image) return image.error();
    return SheetPixels{image->width, image->height, std::move(image->rgba)};
  }
  Result<std::string> png = sheetPng(project, sheet, source.get(), limits);
  if (!png) return png.error();
  Result<image::Image> image = image::decodePng(*png, std::string(project.str(s.filename)), limits);
  if (!image) return image.error();
  return SheetPixels{image->width, image->height, std::move(image->rgba)};
}

}  // namespace

// Running out of memory is an error, as for loading (load_project.cpp): a game decoding its
// textures, or a converter, gets an Error rather than an exception.
Status writeCompiledProject(const Project& project, const std::string& outPath, const ConvertOptions& options) {
  try {
    return writeProject(project, outPath, options);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, outPath, 0, "out of memory while converting");
  }
}

Result<SheetPixels> loadSheetPixels(const Project& project, Index sheet, const LoadLimits& limits) {
  if (sheet >= project.sheets.size()) {
    return runtimeError(ErrorCode::NotFound, "no sheet " + std::to_string(sheet) + " (the project has " +
                                std::to_string(project.sheets.size()) + ")");
  }
  try {
    return sheetPixels(project, sheet, limits);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, std::string(project.str(project.sheets[sheet].filename)), 0,
                     "out of memory while decoding the sheet");
  }
}

}  // namespace hrt
