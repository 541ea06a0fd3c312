// Loading an export: a folder with stage.xml …, or a .tbg archive (the importer, libhrt_import).
// Compiled .hrt files open here too; a game that ships only those needs hrt/open.hpp alone.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "hrt/export.hpp"
#include "hrt/open.hpp"

namespace hrt {

// Reads and compiles an export. Fails on the first error (file:line and the problem); problems
// that do not prevent evaluation are returned as warnings.
// `path` is a folder, a .tbg archive or a compiled .hrt (told apart by content, not by name).
HRT_API Result<LoadedProject> loadProject(const std::string& path, const LoadOptions& options = {});

// The same from the bytes of one file: a .tbg (ZIP) or a .hrt, told apart by their first bytes
// ("PK" or the .hrt magic), not by `name`, which names the input in messages. The bytes are
// copied. A .tbg read this way has its sheets' PNGs embedded in the project (there is no file to
// read them from later), so hrt::loadSheetPixels works; readExportFile does not (no origin).
HRT_API Result<LoadedProject> loadProject(std::span<const std::byte> bytes, std::string_view name,
                                  const LoadOptions& options = {});

// The same through a reader (a .tbg is read whole, up to options.limits.maxTotalBytes).
HRT_API Result<LoadedProject> loadProject(ByteReader& reader, std::string_view name, const LoadOptions& options = {});

// Checks an export as thoroughly as possible and returns every problem found (errors and
// warnings), including those loadProject tolerates, and decodes every image.
HRT_API Diagnostics validateExport(const std::string& path, const LoadOptions& options = {});

// The bytes of one file of the export `project` was loaded from, whatever its container: a folder,
// a .tbg archive, or the export a .hrt file refers to (Project::origin). `relativePath` is relative
// to the export's root ("audio/hop.wav"; a sound's is project.str(project.sounds[i].path)) and may
// not leave it: absolute paths and ".." are refused. Each call opens the export anew, so a game
// reads its sounds once, at load. Errors name the file and say why (not found, no export to read
// from: a .hrt with embedded textures and no export beside it, too large for `limits`).
HRT_API Result<std::string> readExportFile(const Project& project, std::string_view relativePath,
                                   const LoadLimits& limits = {});

// The bytes of one file of a .tbg archive held in memory (`archive`, called `name` in messages),
// with readExportFile's rules: what a project loaded from those bytes cannot read, having no
// export beside it (a sound of a .tbg that an engine read from its pak file).
Result<std::string> readArchiveFile(std::span<const std::byte> archive, std::string_view name,
                                    std::string_view relativePath, const LoadLimits& limits = {});

}  // namespace hrt
