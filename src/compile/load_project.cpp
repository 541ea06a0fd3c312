// loadProject / validateExport: io → xml → compile.
#include <algorithm>
#include <memory>
#include <new>

#include "binary/input_kind.hpp"
#include "binary/project_file.hpp"
#include "binary/project_image.hpp"
#include "compile/clip_selection.hpp"
#include "compile/embed_sheets.hpp"
#include "compile/export_checks.hpp"
#include "compile/load_source.hpp"
#include "compile/loose_sprites.hpp"
#include "compile/project_compiler.hpp"
#include "compile/texture_pages.hpp"
#include "hrt/load.hpp"
#include "io/export_source.hpp"
#include "image/png.hpp"
#include "io/zip_source.hpp"
#include "xml/readers.hpp"

namespace hrt {

namespace {

struct Pipeline {
  io::ExportSource& source;
  const LoadLimits& limits;
  Diagnostics& diagnostics;
  bool thorough;   // validation: decode images, check sounds, keep going after errors
  const std::vector<std::string>& clips;   // LoadOptions::clips: empty reads every clip
  std::optional<Error> firstError;
  bool documentsRead = true;   // false once a required XML file could not be read

  void fail(const Error& e) {
    diagnostics.push_back({Severity::Error, e.where, e.message});
    if (!firstError) firstError = e;
  }

  template <class Doc, class Reader>
  bool readRequired(const char* file, Reader reader, Doc& out) {
    Result<std::string> text = source.read(file);
    if (!text) {
      fail(text.error());
      documentsRead = false;
      return false;
    }
    Result<Doc> doc = reader(*text, file, limits, diagnostics);
    if (!doc) {
      fail(doc.error());
      documentsRead = false;
      return false;
    }
    out = std::move(doc.value());
    return true;
  }

  // Sheets take their pixel size from the PNG (as the reference does) unless the export states it.
  void sizeSheets(xml::SpriteSheetFile& sheets) {
    for (auto& sheet : sheets.sheets) {
      if (sheet.packed) continue;
      const bool stated = sheet.width.value_or(0) > 0 && sheet.height.value_or(0) > 0;
      if (stated && !thorough) continue;
      // The size needs the PNG's first bytes only; validation decodes the whole image.
      Result<std::string> bytes =
          thorough ? source.read(sheet.filename) : source.readHead(sheet.filename, image::kPngSizeBytes);
      if (!bytes) {
        fail(makeError(bytes.error().code, sheets.file, sheet.line, "sheet '" + sheet.name + "' (" + sheet.resolution +
                                                    "): " + bytes.error().toString()));
        continue;
      }
      Result<image::ImageSize> size = image::readPngSize(*bytes, sheet.filename);
      if (!size) {
        fail(size.error());
        continue;
      }
      if (thorough) {
        Result<image::Image> image = image::decodePng(*bytes, sheet.filename, limits);
        if (!image) fail(image.error());
      }
      if (stated && (*sheet.width != size->width || *sheet.height != size->height)) {
        diagnostics.push_back({Severity::Warning, {sheets.file, sheet.line, -1},
                               "sheet '" + sheet.name + "' states " + std::to_string(*sheet.width) + "x" +
                                   std::to_string(*sheet.height) + " but " + sheet.filename + " is " +
                                   std::to_string(size->width) + "x" + std::to_string(size->height)});
      }
      sheet.width = size->width;
      sheet.height = size->height;
    }
  }

  std::optional<compile::ExportDocuments> readAll() {
    compile::ExportDocuments docs;
    bool ok = readRequired("stage.xml", xml::readStage, docs.stage);
    // A load naming its clips reads only what they play from the other files.
    std::optional<compile::ClipSelection> selection;
    if (ok && !clips.empty()) {
      Result<compile::ClipSelection> selected = compile::selectClips(docs.stage, clips);
      if (!selected) {
        fail(selected.error());
        return std::nullopt;
      }
      selection = std::move(selected.value());
    }
    const bool some = selection.has_value();
    // The readers with the names to read (null: all of them).
    const auto reading = [](auto reader, const xml::NameSet* names) {
      return [reader, names](std::string_view text, const std::string& file, const LoadLimits& l, Diagnostics& d) {
        return reader(text, file, l, d, names);
      };
    };
    ok = readRequired("skeleton.xml", reading(xml::readSkeletons, some ? &selection->skeletons : nullptr),
                      docs.skeletons) && ok;
    ok = readRequired("animation.xml", reading(xml::readAnimations, some ? &selection->animations : nullptr),
                      docs.animations) && ok;
    ok = readRequired("drawingAnimation.xml",
                      reading(xml::readDrawingAnimations, some ? &selection->drawingAnimations : nullptr),
                      docs.drawingAnimations) && ok;
    std::optional<xml::NameSet> sheets;
    if (selection) sheets = compile::sheetsNamedBy(docs.drawingAnimations);
    const xml::NameSet* sheetNames = sheets ? &*sheets : nullptr;
    if (source.exists("spriteSheets.xml")) {
      ok = readRequired("spriteSheets.xml", reading(xml::readSpriteSheets, sheetNames), docs.spriteSheets) && ok;
    } else {
      Result<xml::SpriteSheetFile> loose = compile::readLooseSprites(source, limits, diagnostics, sheetNames);
      if (!loose) {
        fail(loose.error());
        ok = false;
      } else {
        docs.spriteSheets = std::move(loose.value());
        if (thorough) {
          for (const auto& sheet : docs.spriteSheets.sheets) {
            Result<image::Image> image = compile::assemblePackedSheet(source, sheet, limits);
            if (!image) fail(image.error());
          }
        }
      }
    }
    if (!ok && !thorough) return std::nullopt;
    sizeSheets(docs.spriteSheets);
    if (firstError && !thorough) return std::nullopt;
    return docs;
  }
};

// Names the export a problem's file lies in (files are export-relative; a message about the
// export itself already names it).
void placeInExport(Location& where, const std::string& exportPath) {
  if (where.file.empty() || exportPath.empty() || where.file == exportPath || !where.container.empty()) return;
  if (where.file.rfind(exportPath, 0) == 0) return;
  where.container = exportPath;
}

Error inExport(Error error, const std::string& exportPath) {
  placeInExport(error.where, exportPath);
  return error;
}

void placeInExport(Diagnostics& diagnostics, const std::string& exportPath) {
  for (Diagnostic& d : diagnostics) placeInExport(d.where, exportPath);
}

}  // namespace

Result<LoadedProject> loadProject(io::ExportSource& source, const LoadOptions& options, SheetImages images) {
  LoadedProject loaded;
  Pipeline pipeline{source, options.limits, loaded.diagnostics, false, options.clips, std::nullopt, true};
  std::optional<compile::ExportDocuments> docs = pipeline.readAll();
  const std::string exportPath = source.description();
  placeInExport(loaded.diagnostics, exportPath);
  if (!docs) return inExport(*pipeline.firstError, exportPath);
  Result<ProjectData> data = compile::compileProject(*docs, options.limits, loaded.diagnostics);
  placeInExport(loaded.diagnostics, exportPath);
  if (!data) return inExport(data.error(), exportPath);
  if (Status paged = compile::splitSheetsIntoPages(data.value(), options.maxTextureSide); !paged) {
    return inExport(paged.error(), exportPath);
  }
  Project project = binary::packProject(data.value());
  if (images == SheetImages::Embedded) {
    if (Status embedded = embedSheetImages(data.value(), project, &source, options.limits); !embedded) {
      return inExport(embedded.error(), exportPath);
    }
    project = binary::packProject(data.value());
  }
  // The compiled image must pass the same verification as a file from disk: what the compiler
  // accepts, every reader of .hrt files accepts too (cheap next to parsing).
  Result<Project> verified = binary::openImage(binary::imageOf(project), source.description(), options.limits);
  if (!verified) {
    return Error{verified.error().code, verified.error().where, "compiled project fails verification: " + verified.error().message};
  }
  if (images == SheetImages::FromSource) project.origin = source.description();
  loaded.project = std::make_shared<const Project>(std::move(project));
  return loaded;
}

namespace {

Result<LoadedProject> loadFromPath(const std::string& path, const LoadOptions& options) {
  if (binary::isProjectFile(path)) return openCompiledProject(path, options);
  Result<std::unique_ptr<io::ExportSource>> source = io::openExport(path, options.limits);
  if (!source) return source.error();
  return loadProject(**source, options);   // folders and archives describe themselves by `path`
}

// A .tbg or a .hrt through a reader, told apart by its first bytes.
Result<LoadedProject> loadFromReader(ByteReader& reader, const std::string& name, const LoadOptions& options) {
  std::byte head[8] = {};
  const size_t headSize = static_cast<size_t>(std::min<uint64_t>(reader.size(), sizeof head));
  const std::span<std::byte> first(head, headSize);
  if (Status s = reader.read(0, first); !s) {
    Error e = s.error();
    if (e.where.file.empty()) e.where.file = name;
    e.message = "cannot read the first bytes: " + e.message;
    return e;
  }
  const binary::InputKind kind = binary::kindOfBytes(first);
  if (kind == binary::InputKind::Compiled) return openCompiledProject(reader, name, options);
  if (kind != binary::InputKind::Archive) {
    return makeError(ErrorCode::Unsupported, name, 0, "neither a .tbg (ZIP) archive nor a compiled .hrt (it starts with bytes " +
                                  io::hexBytes(std::string_view(reinterpret_cast<const char*>(first.data()), first.size())) + "); an export folder opens by its path");
  }
  const uint64_t size = reader.size();
  if (size > options.limits.maxTotalBytes || size > std::string().max_size()) {
    return makeError(ErrorCode::Limit, name, 0, "archive of " + std::to_string(size) + " bytes exceeds the limit of " +
                                  std::to_string(options.limits.maxTotalBytes));
  }
  // The archive whole in memory, as openZipFile keeps archives of ordinary size: libzip then
  // reads its entries in place.
  std::string bytes(static_cast<size_t>(size), '\0');
  if (Status s = binary::readAll(reader, std::as_writable_bytes(std::span<char>(bytes)), name); !s) return s.error();
  Result<std::unique_ptr<io::ExportSource>> source = io::openZipMemory(std::move(bytes), name, options.limits);
  if (!source) return source.error();
  return loadProject(**source, options, SheetImages::Embedded);
}

}  // namespace

// Running out of memory is an error like any other: everything built so far is owned by values
// that unwind, so the caller gets an Error, not an exception.
Result<LoadedProject> loadProject(const std::string& path, const LoadOptions& options) {
  try {
    return loadFromPath(path, options);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, path, 0, "out of memory while loading");
  }
}

Result<LoadedProject> loadProject(ByteReader& reader, std::string_view name, const LoadOptions& options) {
  const std::string file(name);
  try {
    return loadFromReader(reader, file, options);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, file, 0, "out of memory while loading");
  }
}

Result<LoadedProject> loadProject(std::span<const std::byte> bytes, std::string_view name, const LoadOptions& options) {
  MemoryReader reader(bytes);
  return loadProject(reader, name, options);
}

Diagnostics validateExport(io::ExportSource& source, const LoadOptions& options) {
  Diagnostics diagnostics;
  const std::vector<std::string> everyClip;   // validation checks the whole export
  Pipeline pipeline{source, options.limits, diagnostics, true, everyClip, std::nullopt, true};
  std::optional<compile::ExportDocuments> docs = pipeline.readAll();
  // Compiling without one of the files would only repeat its error as names it cannot resolve.
  if (!docs || !pipeline.documentsRead) {
    placeInExport(diagnostics, source.description());
    return diagnostics;
  }
  Result<ProjectData> project = compile::compileProject(*docs, options.limits, diagnostics);
  compile::checkExport(*docs, project ? &project.value() : nullptr, diagnostics);
  if (project) {
    if (Status paged = compile::splitSheetsIntoPages(project.value(), options.maxTextureSide); !paged) {
      diagnostics.push_back({Severity::Error, paged.error().where, paged.error().message});
    }
  }
  if (project) {
    for (const Sound& s : project->sounds) {
      if (!source.exists(std::string(project->str(s.path)))) {
        diagnostics.push_back({Severity::Warning, {"stage.xml", 0, -1},
                               "sound '" + std::string(project->str(s.name)) + "' has no file " +
                                   std::string(project->str(s.path))});
      }
    }
  }
  placeInExport(diagnostics, source.description());
  return diagnostics;
}

namespace {

Diagnostics validateFromPath(const std::string& path, const LoadOptions& options) {
  if (binary::isProjectFile(path)) {
    Result<Project> compiled = binary::readProjectFile(path, options.limits);
    if (!compiled) return {{Severity::Error, compiled.error().where, compiled.error().message}};
    return {};
  }
  Result<std::unique_ptr<io::ExportSource>> source = io::openExport(path, options.limits);
  if (!source) return {{Severity::Error, source.error().where, source.error().message}};
  return validateExport(**source, options);
}

}  // namespace

Diagnostics validateExport(const std::string& path, const LoadOptions& options) {
  try {
    return validateFromPath(path, options);
  } catch (const std::bad_alloc&) {
    return {{Severity::Error, {path, 0}, "out of memory while validating"}};
  }
}

}  // namespace hrt
